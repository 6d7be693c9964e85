// CSV lines as RFC 4180 quotes them, with the spaces around fields dropped.
#include "Libs/Text/CsvLine.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace tessera
{
using Fields = std::vector<std::string>;

TEST(CsvLine, SplitsAtCommasAndDropsTheSpacesAroundFields)
{
  EXPECT_EQ(splitCsvLine("a,b , c"), (Fields{"a", "b", "c"}));
  EXPECT_EQ(splitCsvLine(" 1.5 ,\t-2"), (Fields{"1.5", "-2"}));
}

TEST(CsvLine, KeepsEmptyFieldsAndDropsACarriageReturn)
{
  EXPECT_EQ(splitCsvLine("a,,b,\r"), (Fields{"a", "", "b", ""}));
  EXPECT_EQ(splitCsvLine(""), (Fields{""}));
}

TEST(CsvLine, AQuotedFieldHoldsCommasAndDoubledQuotes)
{
  EXPECT_EQ(splitCsvLine(R"("a, b",x)"), (Fields{"a, b", "x"}));
  EXPECT_EQ(splitCsvLine(R"("say ""cheese""" , 2)"), (Fields{R"(say "cheese")", "2"}));
  EXPECT_EQ(splitCsvLine(R"(" spaced ")"), (Fields{" spaced "}));
}

TEST(CsvLine, AnOpenQuoteOrTextAfterAClosingQuoteSaysWhere)
{
  try
  {
    splitCsvLine(R"(a,"open)");
    FAIL() << "no error";
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_STREQ(e.what(), "the quote at character 3 is never closed");
  }
  try
  {
    splitCsvLine(R"("a"b,c)");
    FAIL() << "no error";
  }
  catch(const std::invalid_argument& e)
  {
    EXPECT_STREQ(e.what(), "text after the closing quote at character 4");
  }
  EXPECT_THROW(splitCsvLine(R"(a"b)"), std::invalid_argument);
}

TEST(CsvLine, AFieldWrittenComesBackAsItWas)
{
  for(const std::string field : {"plain", "a, b", "say \"hi\"", " padded ", ""})
    EXPECT_EQ(splitCsvLine(csvField(field) + ",x"), (Fields{field, "x"})) << field;
}
} // namespace tessera

#include "Modules/Communication/NoTeammates/NoTeammates.h"

namespace tessera
{
MAKE_MODULE(NoTeammates)
} // namespace tessera

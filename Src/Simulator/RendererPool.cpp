#include "Simulator/RendererPool.h"

#include <algorithm>
#include <utility>

namespace tessera
{
RendererPool::RendererPool(int threads, const Scene& scene, const RobotDimensions& dimensions)
    : own(std::make_unique<Renderer>(scene, dimensions))
{
  const int others = std::max(threads, 1) - 1;
  busy = static_cast<std::size_t>(others);
  try
  {
    for(int i = 0; i < others; ++i)
      workers.emplace_back([this, &scene, &dimensions] { serve(scene, dimensions); });
  }
  catch(...)
  {
    // The threads that did start count themselves down; the ones that did not never will.
    std::lock_guard lock(mutex);
    busy -= static_cast<std::size_t>(others) - workers.size();
    if(!error)
      error = std::current_exception();
  }
  // The scene and dimensions are only read while the renderers are made: wait for all of them.
  std::unique_lock lock(mutex);
  finished.wait(lock, [this] { return busy == 0; });
  if(error)
  {
    stopping = true;
    lock.unlock();
    started.notify_all();
    for(std::thread& t : workers)
      t.join();
    std::rethrow_exception(error);
  }
}

RendererPool::~RendererPool()
{
  {
    std::lock_guard lock(mutex);
    stopping = true;
  }
  started.notify_all();
  for(std::thread& t : workers)
    t.join();
}

void RendererPool::serve(const Scene& scene, const RobotDimensions& dimensions)
{
  std::unique_ptr<Renderer> renderer;
  std::uint64_t seen = 0;
  {
    std::exception_ptr failure;
    try
    {
      renderer = std::make_unique<Renderer>(scene, dimensions);
    }
    catch(...)
    {
      failure = std::current_exception();
    }
    std::lock_guard lock(mutex);
    if(failure && !error)
      error = failure;
    seen = batch;
    if(--busy == 0)
      finished.notify_all();
  }
  for(;;)
  {
    {
      std::unique_lock lock(mutex);
      started.wait(lock, [&] { return stopping || batch != seen; });
      if(stopping)
        return;
      seen = batch;
    }
    work(*renderer);
    std::lock_guard lock(mutex);
    if(--busy == 0)
      finished.notify_all();
  }
}

void RendererPool::work(Renderer& renderer)
{
  for(std::size_t i = next.fetch_add(1); i < count; i = next.fetch_add(1))
    try
    {
      (*job)(i, renderer);
    }
    catch(...)
    {
      std::lock_guard lock(mutex);
      if(!error || i < errorIndex)
      {
        error = std::current_exception();
        errorIndex = i;
      }
    }
}

void RendererPool::run(std::size_t n, const Job& batchJob)
{
  {
    std::lock_guard lock(mutex);
    job = &batchJob;
    count = n;
    next = 0;
    error = nullptr;
    busy = workers.size();
    ++batch;
  }
  started.notify_all();
  work(*own);
  std::unique_lock lock(mutex);
  finished.wait(lock, [this] { return busy == 0; });
  job = nullptr;
  if(error)
    std::rethrow_exception(std::exchange(error, nullptr));
}
} // namespace tessera

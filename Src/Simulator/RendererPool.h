// A few threads, each with a Renderer of its own, sharing out batches of jobs: run(n, job)
// calls job(i, renderer) once for every i in [0, n) on whichever thread is free and returns
// when all are done. An OSMesa context is current in one thread at a time, so each thread
// creates its renderer itself and only that thread ever draws with it. The calling thread is
// one of the threads (renderer 0): with one thread there is no other thread at all.
// Mesa's llvmpipe rasterizes the scenes of all contexts of a process one after another on
// its own threads (one rasterizer a process, LP_NUM_THREADS); side by side run the rest of
// a view (vertices, binning, the conversion to YUV422) and whatever else the jobs do.
#pragma once

#include "Simulator/Renderer.h"

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace tessera
{
class RendererPool
{
public:
  using Job = std::function<void(std::size_t index, Renderer& renderer)>;

  /** Starts `threads` - 1 threads (at least one thread in all); throws if a renderer cannot be made. */
  RendererPool(int threads, const Scene& scene, const RobotDimensions& dimensions = {});
  ~RendererPool();
  RendererPool(const RendererPool&) = delete;
  RendererPool& operator=(const RendererPool&) = delete;

  int threads() const { return static_cast<int>(workers.size()) + 1; }
  /** The calling thread's renderer. */
  Renderer& renderer() { return *own; }

  /**
   * Runs job(i, renderer) for i = 0 .. n - 1 on all threads; the jobs must not touch each
   * other's data. If jobs throw, rethrows the exception of the lowest i after all have run.
   */
  void run(std::size_t n, const Job& job);

private:
  void work(Renderer& renderer);
  void serve(const Scene& scene, const RobotDimensions& dimensions);

  std::unique_ptr<Renderer> own;
  std::vector<std::thread> workers;

  std::mutex mutex;
  std::condition_variable started, finished;
  std::uint64_t batch = 0; // counts run() calls: a worker's cue that there is work
  bool stopping = false;
  std::size_t busy = 0; // threads still in this batch, or still making their renderer
  const Job* job = nullptr;
  std::size_t count = 0;
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::size_t errorIndex = 0;
};
} // namespace tessera

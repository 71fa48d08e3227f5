// Raster over threads: the rasterizer calls the Assembler (pipeline.cpp) makes during a draw,
// recorded and run by a pool of threads, each on its own band of framebuffer rows, while the calling
// thread goes on with the vertex stage and primitive assembly. Every thread runs every command in
// the order it was made, clipped to its rows, so each pixel sees its primitives in order and the
// image is the same for any number of threads (a pixel's value depends only on its primitive and
// its position: raster.cpp evaluates the edge functions and planes at the pixel itself).
//
// GLFF_NUM_THREADS sets the number of raster threads (as LP_NUM_THREADS does llvmpipe's); the
// default is the number of cores. With 1, or for a draw too small to be worth a hand-over, the
// Assembler calls the rasterizer itself: that direct path always exists beside this one.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "raster.h"

namespace glff {

// The number of raster threads: GLFF_NUM_THREADS (1 to 64), else the number of cores.
int rasterThreadCount();
// The smallest draw (primitive-stream vertices) handed to the threads: GLFF_THREAD_MIN_VERTICES,
// else 3072; smaller draws are not worth the hand-over. (The tests set 0, so that every draw of the
// corpus goes through the threads.)
uint32_t rasterThreadMinVertices();

class RasterThreads {
 public:
  explicit RasterThreads(int threads);
  ~RasterThreads();
  RasterThreads(const RasterThreads&) = delete;
  RasterThreads& operator=(const RasterThreads&) = delete;

  int threads() const { return static_cast<int>(workers_.size()); }

  // A draw's rasterizer states, which the commands name by index, and its vertices, which
  // batchTriangle names by index; the vertices must stay until waitForSet(set) or finish().
  // Two draws can be in flight: `set` (0 or 1) names the copy of the states this draw uses,
  // which begin() rewrites: the caller has waited for it first (waitForSet, which the vertex
  // outputs of the set need before they are written anyway).
  void begin(const RasterState* const* states, int count, const VertexOutputs* vertices, int set);
  // Waits until the last draw that used `set` is done (its states and vertices are free).
  void waitForSet(int set) { waitFor(setDone_[set]); }
  // A triangle of three batch vertices as they are (llvmpipe's own setup: setupFtz, the last
  // vertex provoking), without copying them.
  void batchTriangle(int state, uint32_t i0, uint32_t i1, uint32_t i2);
  void triangle(int state, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, const ClipVertex& provoking,
                bool setupFtz);
  void line(int state, const ClipVertex& a, const ClipVertex& b);
  void point(int state, const ClipVertex& a);
  // Hands the commands recorded so far to the threads, without waiting.
  void flush();
  // Returns once every command since begin() is in the framebuffer.
  void finish();

  static constexpr int kMaxStates = 2;

 private:
  enum class Kind : uint8_t { BatchTriangle, Triangle, Line, Point };
  // A primitive: batch vertex indices (BatchTriangle), or where its copied vertices start in the
  // chunk's vertex pool (a[0]).
  struct Command {
    Kind kind;
    uint8_t state;
    bool setupFtz;
    uint32_t a[3];
  };
  static constexpr size_t kChunkCommands = 4096;
  static constexpr size_t kChunkVertices = 2048;
  static constexpr uint64_t kRing = 4;
  struct Chunk {
    size_t n = 0, nv = 0;
    int set = 0;                            // which of banded_ the commands' states are in
    const VertexOutputs* vertices = nullptr;  // what BatchTriangle indexes
    Command cmd[kChunkCommands];
    ClipVertex v[kChunkVertices];
  };

  // Room for a command with `vertices` copied vertices in the chunk being filled.
  Command& next(size_t vertices);
  void waitFor(uint64_t chunks);  // until the threads have done the first `chunks` chunks
  void publishIfFull();
  void publish();
  void work(int t);

  std::vector<std::thread> workers_;
  std::vector<std::unique_ptr<Chunk>> ring_;
  // Each worker's copies of the draw's states, cut to its band of rows.
  std::vector<std::vector<RasterState>> banded_[2];
  uint64_t setDone_[2] = {0, 0};  // published() at the end of the last draw that used each set
  int set_ = 0;
  const VertexOutputs* vertices_ = nullptr;
  std::mutex m_;
  std::condition_variable work_, done_;
  uint64_t published_ = 0;          // chunks handed to the workers
  std::vector<uint64_t> consumed_;  // per worker: chunks it has finished
  bool stop_ = false;
  Chunk* filling_ = nullptr;
};

}  // namespace glff

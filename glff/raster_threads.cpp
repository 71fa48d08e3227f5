// Raster over threads (raster_threads.h).
#include "raster_threads.h"

#include <algorithm>
#include <cstdlib>

namespace glff {

int rasterThreadCount() {
  static const int n = [] {
    if (const char* env = std::getenv("GLFF_NUM_THREADS")) {
      const int v = std::atoi(env);
      if (v >= 1) return std::min(v, 64);
    }
    const unsigned cores = std::thread::hardware_concurrency();
    return cores ? static_cast<int>(std::min(cores, 64u)) : 1;
  }();
  return n;
}

uint32_t rasterThreadMinVertices() {
  static const uint32_t n = [] {
    if (const char* env = std::getenv("GLFF_THREAD_MIN_VERTICES")) return static_cast<uint32_t>(std::strtoul(env, nullptr, 10));
    return 3072u;
  }();
  return n;
}

RasterThreads::RasterThreads(int threads) : banded_{std::vector<std::vector<RasterState>>(threads), std::vector<std::vector<RasterState>>(threads)}, consumed_(threads, 0) {
  // Default-initialised: the commands are written before they are read (no 1.3 MB memset).
  for (uint64_t i = 0; i < kRing; ++i) ring_.push_back(std::unique_ptr<Chunk>(new Chunk));
  for (int t = 0; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

RasterThreads::~RasterThreads() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  work_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void RasterThreads::begin(const RasterState* const* states, int count, const VertexOutputs* vertices, int set) {
  set_ = set;
  vertices_ = vertices;
  // Bands of whole rows, split evenly over the writable rectangle of the first state (all of a
  // draw's states share it).
  const int y0 = states[0]->y0, y1 = std::max(states[0]->y0, states[0]->y1);
  const int n = threads();
  for (int t = 0; t < n; ++t) {
    const int b0 = y0 + static_cast<int>((static_cast<int64_t>(y1 - y0) * t) / n);
    const int b1 = y0 + static_cast<int>((static_cast<int64_t>(y1 - y0) * (t + 1)) / n);
    std::vector<RasterState>& mine = banded_[set][t];
    mine.clear();
    for (int i = 0; i < count; ++i) mine.push_back(*states[i]);
    for (RasterState& rs : mine) {
      rs.y0 = std::max(rs.y0, b0);
      rs.y1 = std::min(rs.y1, b1);
    }
  }
  filling_ = nullptr;
}

RasterThreads::Command& RasterThreads::next(size_t vertices) {
  if (filling_ && filling_->nv + vertices > kChunkVertices) publish();
  if (!filling_) {
    // The ring slot of the next chunk is free once every worker has finished what it held.
    std::unique_lock<std::mutex> lock(m_);
    done_.wait(lock, [&] {
      return std::all_of(consumed_.begin(), consumed_.end(), [&](uint64_t c) { return c + kRing > published_; });
    });
    filling_ = ring_[published_ % kRing].get();
    filling_->n = filling_->nv = 0;
    filling_->set = set_;
    filling_->vertices = vertices_;
  }
  Command& c = filling_->cmd[filling_->n++];
  c.a[0] = static_cast<uint32_t>(filling_->nv);
  filling_->nv += vertices;
  return c;
}

void RasterThreads::publishIfFull() {
  if (filling_->n == kChunkCommands) publish();
}

void RasterThreads::publish() {
  {
    std::lock_guard<std::mutex> lock(m_);
    ++published_;
  }
  filling_ = nullptr;
  work_.notify_all();
}

void RasterThreads::batchTriangle(int state, uint32_t i0, uint32_t i1, uint32_t i2) {
  Command& cmd = next(0);
  cmd.kind = Kind::BatchTriangle;
  cmd.state = static_cast<uint8_t>(state);
  cmd.setupFtz = true;
  cmd.a[0] = i0;
  cmd.a[1] = i1;
  cmd.a[2] = i2;
  publishIfFull();
}

void RasterThreads::triangle(int state, const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                             const ClipVertex& provoking, bool setupFtz) {
  Command& cmd = next(4);
  cmd.kind = Kind::Triangle;
  cmd.state = static_cast<uint8_t>(state);
  cmd.setupFtz = setupFtz;
  ClipVertex* v = &filling_->v[cmd.a[0]];
  v[0] = a;
  v[1] = b;
  v[2] = c;
  v[3] = provoking;
  publishIfFull();
}

void RasterThreads::line(int state, const ClipVertex& a, const ClipVertex& b) {
  Command& cmd = next(2);
  cmd.kind = Kind::Line;
  cmd.state = static_cast<uint8_t>(state);
  ClipVertex* v = &filling_->v[cmd.a[0]];
  v[0] = a;
  v[1] = b;
  publishIfFull();
}

void RasterThreads::point(int state, const ClipVertex& a) {
  Command& cmd = next(1);
  cmd.kind = Kind::Point;
  cmd.state = static_cast<uint8_t>(state);
  filling_->v[cmd.a[0]] = a;
  publishIfFull();
}

void RasterThreads::flush() {
  if (filling_ && filling_->n) publish();
  filling_ = nullptr;
  setDone_[set_] = published_;
}

void RasterThreads::waitFor(uint64_t n) {
  std::unique_lock<std::mutex> lock(m_);
  done_.wait(lock, [&] { return std::all_of(consumed_.begin(), consumed_.end(), [&](uint64_t c) { return c >= n; }); });
}

void RasterThreads::finish() {
  flush();
  waitFor(published_);
}

void RasterThreads::work(int t) {
  mesa::DenormalMode::set(true);  // lp_rast's mode; each primitive sets what its setup needs
  for (;;) {
    uint64_t index;
    {
      std::unique_lock<std::mutex> lock(m_);
      work_.wait(lock, [&] { return stop_ || published_ > consumed_[t]; });
      if (published_ <= consumed_[t]) return;  // stopping, nothing left
      index = consumed_[t];
    }
    const Chunk& chunk = *ring_[index % kRing];
    const std::vector<RasterState>& states = banded_[chunk.set][t];
    const VertexOutputs* vertices = chunk.vertices;
    for (size_t i = 0; i < chunk.n; ++i) {
      const Command& c = chunk.cmd[i];
      const RasterState& rs = states[c.state];
      if (rs.y0 >= rs.y1) continue;
      // The copied vertices of a Triangle, Line or Point command (a BatchTriangle's a[] are batch
      // indices, which may lie past the chunk's pool: no pointer is formed from them).
      const ClipVertex* v = c.kind == Kind::BatchTriangle ? nullptr : &chunk.v[c.a[0]];
      switch (c.kind) {
        case Kind::BatchTriangle: {
          // Rows outside the band by more than a pixel cannot be covered (setup snaps y - 0.5 to
          // 1/256 of a pixel); NaN does not compare, and goes on to setup, which rejects it.
          const float* wy = vertices->win[1].data();
          const float y0 = wy[c.a[0]], y1 = wy[c.a[1]], y2 = wy[c.a[2]];
          if ((y0 < rs.y0 - 1.0f && y1 < rs.y0 - 1.0f && y2 < rs.y0 - 1.0f) ||
              (y0 > rs.y1 + 1.0f && y1 > rs.y1 + 1.0f && y2 > rs.y1 + 1.0f))
            break;
          const unsigned slots = rasterColorSlots(rs);
          ClipVertex tri[3];
          for (int k = 0; k < 3; ++k) loadRasterVertex(*vertices, c.a[k], slots, tri[k]);
          rasterTriangle(rs, tri[0], tri[1], tri[2], tri[2], true);
          break;
        }
        case Kind::Triangle: rasterTriangle(rs, v[0], v[1], v[2], v[3], c.setupFtz); break;
        case Kind::Line: rasterLine(rs, v[0], v[1]); break;
        case Kind::Point: rasterPoint(rs, v[0]); break;
      }
    }
    {
      std::lock_guard<std::mutex> lock(m_);
      ++consumed_[t];
    }
    done_.notify_all();
  }
}

}  // namespace glff

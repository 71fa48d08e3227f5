// The data that flows between the stages of pipeline.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "stage_arrays.h"
#include "validate.h"

namespace glff {

// Colour slots a vertex carries out of lighting (gallium COL0, COL1, BFC0, BFC1).
enum ColorSlot { kFrontPrimary = 0, kFrontSecondary = 1, kBackPrimary = 2, kBackSecondary = 3 };

// Per-vertex results of the transform and lighting stages, one array per component.
struct VertexOutputs {
  StageArray<float> clip[4];   // clip coordinates x, y, z, w
  StageArray<float> win[4];    // window x, y (gallium, y down), z, and 1/w
  StageArray<uint32_t> mask;   // clip mask (generate_clipmask bits, clip.cpp)
  StageArray<float> pos[3];    // lighting-space vertex position (only when lighting needs it)
  StageArray<float> nrm[3];    // lighting-space normal (only when lighting)
  StageArray<float> color[4][4];  // [ColorSlot][r,g,b,a], clamped to [0,1]
  StageArray<float> fog;          // the fog coordinate the fragment stage interpolates (with fog on)
  StageArray<float> tex[4];       // unit 0's texture coordinates s, t, r, q (with texturing on)
  void resize(size_t n, bool lit, bool fog, bool textured = false);
};

// A vertex as the clipper and the rasterizer see it: position plus the colours setup may read.
struct ClipVertex {
  float clip[4];
  float win[4];    // x, y, z, 1/w
  float color[4][4];
  float fog;       // fog coordinate, interpolated perspective-correctly whatever the shade model
  float tex[4];    // unit 0's texture coordinates (with texturing on)
  uint32_t mask;
  uint8_t edgeflag;  // glEdgeFlag: may an unfilled polygon draw the edge that starts here
  // Which vertex of the draw module this is, for the vbuf stage's vertex sharing (the Assembler in
  // pipeline.cpp): the same id is the same vertex_header; kNewClipVertex marks one the clipper made.
  uint64_t id;
};

constexpr uint64_t kNewClipVertex = ~0ull;

// Batch vertex i of the vertex stage's outputs as a ClipVertex: positions, colours, fog coordinate
// and clip mask (the Assembler adds the edge flag and the id).
void loadClipVertex(const VertexOutputs& out, uint32_t i, ClipVertex& v);
// What rasterTriangle reads of it: window position, fog coordinate, and the colour slots in
// `slots` (bit ColorSlot); the rest is left as it is.
void loadRasterVertex(const VertexOutputs& out, uint32_t i, unsigned slots, ClipVertex& v);

struct RasterState;  // raster.h

// The instruction sets the vertex stage is compiled for (lanes.h): the best the CPU has, unless
// GLFF_ISA=scalar|avx2|avx512 asks for less. All give the same bits.
enum class VertexIsa { Scalar, Avx2, Avx512 };
VertexIsa hostVertexIsa();
bool vertexIsaSupported(VertexIsa isa);
const char* vertexIsaName(VertexIsa isa);
void transformVertices(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out);
void transformVerticesWith(VertexIsa isa, const DerivedState& ds, const VertexBatch& in, VertexOutputs& out);
void lightVertices(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out);
void lightVerticesGeneral(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out);
void lightVerticesWith(VertexIsa isa, const DerivedState& ds, const VertexBatch& in, VertexOutputs& out);
// Which of the 32 specialised lighting kernels a key selects (lighting_kernel.h staticKeyBits).
int lightingKernelIndex(const LightingKey& key);

// The vertex stage's kernels over vertices [begin, end) of the batch, and the per-ISA objects'
// sets of them (vertex_avx2.cpp, vertex_avx512.cpp), null where the object was not built.
using LightRangeKernel = void (*)(const DerivedState&, const VertexBatch&, VertexOutputs&, size_t, size_t);
using TransformRangeKernel = void (*)(const DerivedState&, const VertexBatch&, VertexOutputs&, size_t, size_t);
using ViewportRangeKernel = void (*)(const DerivedState&, VertexOutputs&, size_t, size_t);
struct VertexKernels {
  int lanes;
  const LightRangeKernel* light;  // [lighting key bits] (lighting_kernel.h staticKeyBits)
  TransformRangeKernel transform;
  ViewportRangeKernel viewport;
};
const VertexKernels* vertexKernelsAvx2(bool fma);
const VertexKernels* vertexKernelsAvx512(bool fma);
// The host's kernels for `isa`, null for VertexIsa::Scalar.
const VertexKernels* vertexKernels(VertexIsa isa);

void clampColors(const DerivedState& ds, VertexOutputs& out, size_t n);
void fogCoordinates(const DerivedState& ds, const VertexBatch& in, VertexOutputs& out);
// Unit 0's texture coordinates: the batch's (`perVertex`) or the current ones, through the texture
// matrix when it is not the identity.
void textureCoordinates(const DerivedState& ds, const VertexBatch& in, bool perVertex, const float current[4],
                        VertexOutputs& out);
void viewportAndClipMask(const DerivedState& ds, VertexOutputs& out, size_t n);
void viewportAndClipMaskWith(VertexIsa isa, const DerivedState& ds, VertexOutputs& out, size_t n);

// Runs the whole pipeline over the pending batch (pipeline.cpp).
void drawBatch(ContextImpl& ctx);

}  // namespace glff

// A double-precision evaluator of the GL 1.5 lighting equation (section 2.14.1), written from the
// specification and independent of glff's float pipeline: it reads the GL state a context holds
// (lights, materials, light model, modelview) and gives the exact per-vertex colour, clamped to
// [0,1]. Used to measure how far glff's and Mesa's float results are from the true value.
#pragma once

#include <array>
#include <cstddef>
#include <optional>

#include "context_impl.h"

namespace glff::conformance {

struct ExactVertex {
  std::array<double, 4> position{0, 0, 0, 1};  // object coordinates
  std::array<double, 3> normal{0, 0, 1};
  std::array<double, 4> color{1, 1, 1, 1};     // the current colour (colour material)
  // The vertex's own materials (glMaterial between vertices), else the context's.
  std::optional<std::array<Material, 2>> material;
  // Whether colour material takes the tracked properties from `color`. A draw whose colour is
  // constant lights with the materials the state holds, which are what the colour left in them
  // when colour material last copied it (Mesa's _mesa_update_color_material; its timing is state
  // handling, outside the equation).
  bool colorTracks = true;
};

// Vertex `v` of a draw as the evaluator takes it: its position, normal and colour, and its
// materials where the draw gives them per vertex (ContextImpl::perVertexAttribs).
ExactVertex exactVertexOf(const ContextImpl& state, const VertexBatch& batch, size_t v);

struct ExactColors {
  std::array<double, 4> front{}, back{};                // primary colours, clamped
  std::array<double, 3> frontSecondary{}, backSecondary{};  // separate specular, clamped
};

// Lighting must be enabled in `state`; with it disabled the vertex colour is returned.
ExactColors exactLighting(const ContextImpl& state, const ExactVertex& v);

}  // namespace glff::conformance

#pragma once
// Test support: a small disordered fluid, periodic or between walls sliding at -+U with the
// fluid started in their shear, for pass-level tests that need every kind of pair.
#include "magsph/core/params.hpp"

namespace magsph::testing_support {

/// dx = 0.25, positions jittered by up to 0.2 dx, one thread; between walls gamma_dot = 0.4.
inline SimulationParams disordered_box(BoxParams::Kind kind, double lx, double ly, double lz) {
  SimulationParams p;
  p.box.kind = kind;
  p.box.lx = lx;
  p.box.ly = ly;
  p.box.lz = lz;
  p.fluid.dx = 0.25;
  p.flow.jitter = 0.2;
  if (kind == BoxParams::Kind::Walls) {
    p.flow.shear_rate = 0.4;
    p.flow.initial = FlowParams::Initial::Shear;
  }
  p.threads = 1;
  return p;
}

} // namespace magsph::testing_support

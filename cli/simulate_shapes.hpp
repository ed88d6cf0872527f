#pragma once
// What `simulate --shape` means: one shape every cycle, or a set from which
// each cycle's seed chooses one at random (paper section 5: "each time, the
// seed robot randomly chooses a pre-defined organism").
//   S            that shape every cycle (a library name, a sequence or a file)
//   S1,S2,...    each cycle one of these, at random
//   random       each cycle one of the library's shapes that the strategy can grow
//   random:N     each cycle one of the trees of 2 to N robots (N at most 6)
//                that the strategy can grow
// "Can grow" is the geometric pre-analysis (organisms/shape_analysis.hpp):
// the shape fits the grid beside the socket and, in every order the strategy
// may dock robots in, each robot finds its site open when its turn comes.

#include <string>
#include <vector>

#include "morphcheck/model/protocol.hpp"
#include "morphcheck/organisms/shape.hpp"

namespace morphcheck::cli {

struct SimulateShapes {
  std::vector<organisms::Shape> shapes;  // at least one
  bool random = false;                   // more than one: chosen at random each cycle
  std::size_t largest() const;
};

/// Throws InputError (exit 2) for a word that names no shape, a shape the
/// strategy cannot grow in a set, or a bad N.
SimulateShapes resolve_simulate_shapes(const std::string& argument, model::Strategy strategy);

}  // namespace morphcheck::cli

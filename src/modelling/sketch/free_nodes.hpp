// Nodes that no other curve asked for: where a loop was cut to be stored as curves before anything
// crossed it, or where one stroke ran on smoothly from another's end. They sit wherever the hand
// happened to start, so a network drawn in another order would have them elsewhere; after every
// stroke they are put where the curves that do meet the line say.
#pragma once

#include "modelling/sketch/curve_network.hpp"

namespace airclay {

// A node is free when exactly two curves meet there, running on into each other (the test
// dissolve_node makes), both sharp or both smooth, with no tool's axis on it and off the symmetry
// plane (where mirrored halves join). A chain of curves through free nodes between other nodes P
// and Q becomes one curve; where another curve or chain also joins P and Q it keeps one free node
// at its middle (so no face has two sides), and a chain from P back to P two, at its thirds.
// A loop with no other node keeps its free nodes as they are. Holes follow their curves.
void settle_free_nodes(CurveNetwork& network, double snap_mm);

// Whether node n is free as above. New strokes do not snap to free nodes: they cross or end on the
// curve through it, where they meet it.
bool is_free_node(const CurveNetwork& network, int n, double snap_mm);

}  // namespace airclay

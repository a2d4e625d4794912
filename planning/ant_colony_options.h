#pragma once

#include "planning/potential_field_options.h"

namespace uavsim::planning {

// Parameters of the potential-field ant colony (section 1.2 of the landing study). Defaults
// from its Table 1; gamma = 0 is the plain ant colony baseline (`aco`).
struct AntColonyOptions {
  // Each iteration keeps every ant's path: the count bounds an iteration's memory and time.
  static constexpr int kMaxAnts = 100000;

  int ants = 30;              // in [1, kMaxAnts]
  int iterations = 60;        // at most this many
  int stall_iterations = 15;  // stop once the best has not improved for this many
  double alpha = 1.0;         // pheromone exponent
  double beta = 3.0;          // exponent of eta, the inverse Euclidean distance to the goal
  double gamma = 2.0;         // exponent of Phi, the field heuristic; 0 ignores the fields
  double rho = 0.4;           // evaporation per iteration, in (0, 1]
  double q = 100.0;           // deposit constant Q
  double omega = 1.0;         // clearance weight in the deposit Q / (L + omega / C), metres^2
  // Extra deposits of the global best after each iteration, in units of one ant's deposit.
  double elitist_weight = 1.0;
  // Moves (forward steps and backtracks) an ant may take before it gives up; 0 chooses
  // 10 (nx + ny + nz) + 1000.
  int max_steps = 0;
  PotentialFieldOptions field;  // repulsion radius and which Phi

  // Throws InvalidValue (core/require.h) naming the field of the first option out of its range.
  void validate() const;
};

}  // namespace uavsim::planning

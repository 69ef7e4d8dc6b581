// The preparation friction search (spec section 2, solver/README.md): the
// friction of stage 0 is not given but found, so that the prepared void
// ratio meets specimen.void_ratio. Brent's method (GSL) on e0(mu_prep) -
// target, each evaluation a full stage 0 from the same generated grid (a
// search trial: a driver with a fixed preparation friction that stops after
// stage 0), first in the bracket [0, mu] (dense targets, as the paper did),
// widened to [mu, search max] when mu does not make the specimen loose enough.
#pragma once

#include <functional>

#include "../scene/scene.hpp"
#include "../triaxial/triaxial_driver.hpp"

namespace triax {

class SearchJournal;  // io/search_journal.hpp: the trials kept in files

// The scene of one search trial: a fixed preparation friction.
TriaxialScene search_trial_scene(const TriaxialScene& scene, double mu_deg);

// Called every 1000 steps of a running trial (progress, interruption).
using TrialObserver = std::function<void(const TriaxialDriver& trial)>;

// Runs the search for `scene` and returns its driver, continuing from the
// trial that met the target (stage 0 done, the test friction switched on).
// With a journal, finished trials are looked up before they are run, every
// finished trial is recorded, and the running one is checkpointed and resumed.
// Throws SimulationError, listing the trials, when the target is out of reach.
TriaxialDriver search_preparation_friction(const TriaxialScene& scene, const TrialObserver& observe = {},
                                           SearchJournal* journal = nullptr);

}  // namespace triax

#include "friction_search.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "search_journal.hpp"

namespace triax {

TriaxialScene search_trial_scene(const TriaxialScene& scene, double mu_deg) {
  TriaxialScene s = scene;
  s.preparation_friction_search = false;
  s.preparation_friction_deg = mu_deg;
  return s;
}

namespace {

struct SearchContext {
  std::function<double(double)> f;
};
double call_search_function(double mu, void* ctx) { return static_cast<SearchContext*>(ctx)->f(mu); }

// The trials of one search and the best so far.
class Search {
 public:
  Search(const TriaxialScene& scene, const TrialObserver& observe, SearchJournal* journal)
      : scene_(scene), observe_(observe), journal_(journal) {}

  // One trial: a fresh specimen from the same seed, prepared with friction
  // mu; returns e0(mu) - target.
  double trial(double mu) {
    const double target = scene_.void_ratio;
    if (journal_) {
      if (const std::optional<SearchJournal::Trial> done = journal_->finished(mu)) {
        const double e = done->void_ratio;
        log_.friction_deg.push_back(mu);
        log_.void_ratio.push_back(e);
        log_.steps.push_back(done->steps);
        if (std::abs(e - target) < best_error_) {
          best_error_ = std::abs(e - target);
          best_journal_mu_ = mu;
          best_.reset();
        }
        return e - target;
      }
    }
    std::optional<TriaxialDriver> resumed;
    if (journal_) resumed = journal_->resume(mu);
    TriaxialDriver t = resumed ? std::move(*resumed) : TriaxialDriver(search_trial_scene(scene_, mu));
    if (!resumed) {
      t.stop_after_preparation();
      t.start();
    }
    while (t.advance(1000)) {
      if (journal_) journal_->checkpoint(t);
      if (observe_) observe_(t);
    }
    const double e = t.targeted_void_ratio();
    const double steps = static_cast<double>(t.simulation().step_count());
    log_.friction_deg.push_back(mu);
    log_.void_ratio.push_back(e);
    log_.steps.push_back(steps);
    const bool is_best = std::abs(e - target) < best_error_;
    if (journal_) journal_->record(mu, e, steps, t, is_best);
    if (is_best) {
      best_error_ = std::abs(e - target);
      best_journal_mu_.reset();
      best_.emplace(std::move(t));
    }
    return e - target;
  }

  // The target is proven out of reach: a scene error on the key that set it.
  [[noreturn]] void report(const std::string& what) const {
    std::ostringstream m;
    m << scene_.file << ": key 'specimen.void_ratio': " << scene_.void_ratio << " ("
      << choice_name(scene_.void_ratio_measure) << " e0, preparation.void_ratio_tolerance "
      << scene_.void_ratio_tolerance << ") is out of reach: " << what << " (trials mu_prep/e0:";
    for (std::size_t i = 0; i < log_.friction_deg.size(); ++i)
      m << " " << log_.friction_deg[i] << "/" << log_.void_ratio[i];
    m << ")";
    throw SceneError(m.str());
  }

  double best_error() const { return best_error_; }

  // The run's driver, from the trial that met the target.
  TriaxialDriver result() {
    if (!best_ && best_journal_mu_) best_.emplace(journal_->load_best(*best_journal_mu_));
    return TriaxialDriver(scene_, std::move(*best_), std::move(log_));
  }

 private:
  const TriaxialScene& scene_;
  const TrialObserver& observe_;
  SearchJournal* journal_;
  SearchLog log_;
  std::optional<TriaxialDriver> best_;
  double best_error_ = 1e300;
  std::optional<double> best_journal_mu_;  // the best trial is one the journal holds
};

}  // namespace

TriaxialDriver search_preparation_friction(const TriaxialScene& scene, const TrialObserver& observe,
                                           SearchJournal* journal) {
  const double target = scene.void_ratio;
  const double tol = scene.void_ratio_tolerance;
  Search search(scene, observe, journal);
  // Bracket: [0, mu] first (dense targets, as the paper did), widened to
  // [mu, search_max] (loose targets) when mu is not loose enough.
  double lo = 0.0, hi = std::min(scene.material.friction_angle_deg, scene.preparation_search_max_deg);
  if (hi <= 0) hi = scene.preparation_search_max_deg;
  double f_lo = search.trial(lo);
  if (std::abs(f_lo) > tol) {
    if (f_lo > 0)
      search.report("frictionless preparation already gives e0 = " + std::to_string(f_lo + target) +
                    ", the densest reachable");
    double f_hi = search.trial(hi);
    if (std::abs(f_hi) > tol && f_hi < 0 && hi < scene.preparation_search_max_deg) {
      lo = hi;
      f_lo = f_hi;
      hi = scene.preparation_search_max_deg;
      f_hi = search.trial(hi);
    }
    if (std::abs(f_hi) > tol) {
      if (f_hi < 0)
        search.report("mu_prep = " + std::to_string(hi) + " deg gives only e0 = " + std::to_string(f_hi + target) +
                      ", the loosest reachable");
      // Brent's method on e0(mu) - target in the bracket [lo, hi]. GSL
      // evaluates the bracket ends again; trials are deterministic, so a
      // cache answers those.
      std::vector<std::pair<double, double>> cache{{lo, f_lo}, {hi, f_hi}};
      SearchContext ctx{[&](double mu) {
        for (const auto& [m, f] : cache)
          if (m == mu) return f;
        const double f = search.trial(mu);
        cache.emplace_back(mu, f);
        return f;
      }};
      gsl_function fn{&call_search_function, &ctx};
      std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
          gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
      gsl_root_fsolver_set(solver.get(), &fn, lo, hi);
      for (int iter = 0; iter < 20 && search.best_error() > tol; ++iter) {
        gsl_root_fsolver_iterate(solver.get());
        if (gsl_root_fsolver_x_upper(solver.get()) - gsl_root_fsolver_x_lower(solver.get()) < 0.01) break;
      }
      if (search.best_error() > tol) search.report("the search closed in on mu_prep without meeting the tolerance");
    }
  }
  // Continue from the trial that met the target: stage 0 is done.
  return search.result();
}

}  // namespace triax

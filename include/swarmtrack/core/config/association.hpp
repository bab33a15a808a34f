#pragma once
// Target association parameters (SPEC §3, Algorithm 1).

#include "swarmtrack/core/config/archive.hpp"

#include <string>

namespace swarmtrack::config {

struct CetaConfig {
  std::string ties = "index";       ///< index (CFSFDP tie break) | strict (literal eq. 3)
  double dc_quantile = 0.02;        ///< d_c = this quantile of pairwise distances (paper: "first 2 %")
  int exact_quantile_limit = 3000;  ///< above this N, d_c is a sampled quantile
  int quantile_samples = 200000;    ///< random pairs for the sampled d_c (rank error sd sqrt(q(1-q)/S))

  template <class A>
  void visit(A& a) {
    a.choice("ties", ties, {"index", "strict"}, "density tie rule in eq. (3)");
    a.field("dc_quantile", dc_quantile, "d_c as a quantile of pairwise distances", between(0.0, 1.0));
    a.field("exact_quantile_limit", exact_quantile_limit, "N above which d_c is sampled", atLeast(2));
    a.field("quantile_samples", quantile_samples, "random pairs drawn for the sampled d_c", atLeast(100));
  }
  bool operator==(const CetaConfig&) const = default;
};

struct KmeansConfig {
  std::string init = "kmeans++";  ///< kmeans++ | random
  int local_trials = 0;           ///< kmeans++ candidates per centre; 0: 2 + floor(ln M) (sklearn), 1: plain
  int max_iterations = 1000;      ///< Lloyd iterations cap (convergence: no label changes)

  template <class A>
  void visit(A& a) {
    a.choice("init", init, {"kmeans++", "random"}, "initial centres");
    a.field("local_trials", local_trials,
            "kmeans++ candidates per centre (greedy kmeans++); 0: 2 + floor(ln M) as scikit-learn, 1: plain",
            atLeast(0));
    a.field("max_iterations", max_iterations, "Lloyd iterations cap", atLeast(1));
  }
  bool operator==(const KmeansConfig&) const = default;
};

struct FcmConfig {
  double fuzzifier = 2.0;     ///< m > 1 (2 in the paper's baseline)
  double tolerance = 1e-5;    ///< stop when the max membership change is below this
  int max_iterations = 1000;  ///< iteration cap

  template <class A>
  void visit(A& a) {
    a.field("fuzzifier", fuzzifier, "fuzzifier (> 1)", greaterThan(1.0));
    a.field("tolerance", tolerance, "membership change tolerance", positive());
    a.field("max_iterations", max_iterations, "iteration cap", atLeast(1));
  }
  bool operator==(const FcmConfig&) const = default;
};

struct AssociationConfig {
  std::string clusterer = "ceta";   ///< ceta | kmeans | fcm
  std::string match = "hungarian";  ///< hungarian (one-to-one) | nearest (paper's literal rule)
  bool every_step = false;          ///< re-associate every step (Algorithm 4 read literally)
  CetaConfig ceta;
  KmeansConfig kmeans;
  FcmConfig fcm;

  template <class A>
  void visit(A& a) {
    a.choice("clusterer", clusterer, {"ceta", "kmeans", "fcm"}, "sub-swarm division");
    a.choice("match", match, {"hungarian", "nearest"}, "sub-swarm to target matching");
    a.field("every_step", every_step, "re-associate every step instead of on the trigger");
    a.field("ceta", ceta, "");
    a.field("kmeans", kmeans, "");
    a.field("fcm", fcm, "");
  }
  bool operator==(const AssociationConfig&) const = default;
};

}  // namespace swarmtrack::config

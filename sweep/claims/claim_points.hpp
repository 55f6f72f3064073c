#pragma once
// The finished points of one or more sweep databases, as the paper's claims read them: where a
// point lies (start, couplings, box, perturbation, sweep), what it became (class, shape, RD
// pattern) and every number of its analysis by name.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace amoeba::sweep {

struct ClaimPoint {
  std::string point_id, sweep, profile;
  double kC = 0, k_sigma = 0, L = 0;
  bool perturbed = false;  // the scene's initial.perturbation adds noise or a bias
  // The motility class, or "ill_posed" for a run the model itself stopped.
  std::string motility_class, shape, rd_pattern;
  nlohmann::json analysis;  // `amoeba analyze` output (null for an ill-posed run)

  // kC, k_sigma, L; rd_period, margin, t_reached; a metric by its bare name (mean_speed) or as
  // metrics.NAME; features.NAME. Empty when the point has no such finite number.
  std::optional<double> number(const std::string& name) const;
  // class, shape, rd_pattern, profile, sweep.
  const std::string& label(const std::string& name) const;
};

struct ClaimData {
  std::vector<ClaimPoint> points;
  std::size_t duplicates = 0;  // the same scene in two databases: counted once
  std::size_t unfinished = 0;  // pending, running, failed or interrupted: not counted
};

// Throws InputError naming the database when one is missing or not a sweep database.
ClaimData load_claim_points(const std::vector<std::filesystem::path>& databases);

// The names label() knows, and the values each may take (empty: any).
const std::vector<std::string>& claim_label_fields();
const std::vector<std::string>& claim_label_values(const std::string& field);
// Whether number() knows the name (metrics.* and features.* are open-ended).
bool is_claim_number(const std::string& name);

}  // namespace amoeba::sweep

#pragma once
// Reads a run file (schemas/run-file.md, formats amoeba-run/1 and /2) through the h5 helpers
// only. Snapshots are read one at a time so a long run never has to fit in memory; float32
// fields are read as the doubles they round to.
#include <string>
#include <vector>

#include "analysis/periodic.hpp"
#include "io/h5.hpp"

namespace amoeba::analysis {

struct Snapshot {
  double t = 0;
  Vec2 origin = Vec2::Zero();  // physical coordinates of the box corner (co-moving offset)
  std::vector<double> phi, a;
  std::vector<double> vx, vy;  // empty when the run has no flow

  FieldView phi_view(int N, double L) const { return {phi, N, L}; }
};

class RunReader {
 public:
  // Throws InputError (or h5::Error) when the file lacks what the analysis needs.
  explicit RunReader(const std::string& path);

  double L() const { return L_; }
  int N() const { return N_; }
  const std::string& status() const { return status_; }
  const std::string& stop_reason() const { return stop_reason_; }
  bool has_flow() const { return has_flow_; }
  // Whether the run had snapshot field `name` but its output.fields left it out.
  bool not_kept(const std::string& name) const;
  // "run file has no /snapshots/NAME", saying when the run had the field but did not keep it.
  std::string missing(const std::string& name) const;
  const std::vector<double>& snapshot_times() const { return times_; }
  // Trailing snapshots of an unstable run left out because their phi is not finite.
  std::size_t dropped_snapshots() const { return dropped_; }

  // Snapshot i with phi and a (and the flow when with_flow and present). Throws InputError on
  // non-finite values.
  Snapshot snapshot(std::size_t i, bool with_flow) const;

 private:
  std::vector<double> field_row(const std::string& name, std::size_t i) const;

  h5::Handle file_;
  double L_ = 0;
  int N_ = 0;
  std::string status_, stop_reason_;
  bool has_flow_ = false;
  std::size_t dropped_ = 0;
  std::vector<double> times_;
  std::vector<double> origins_;               // (nsnap, 2)
  std::vector<std::string> kept_, not_kept_;  // snapshot fields held, and left out by the run
};

}  // namespace amoeba::analysis

#pragma once
// Writer of DIR/run.h5 (format: schemas/run-file.md). Each call opens, writes and closes the
// file, so a process killed between calls always leaves a readable file.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/state.hpp"
#include "io/h5.hpp"
#include "io/snapshot_layout.hpp"

namespace amoeba {

class RunFile {
 public:
  explicit RunFile(std::string path) : path_(std::move(path)) {}

  // New file (truncates): attributes, /grid, empty series and snapshot datasets: the fields
  // of `layout` that the state has, each snapshot one compressed chunk.
  void create(const nlohmann::json& resolved_scene, const State& s,
              const SnapshotLayout& layout) const;
  void append_series(const std::vector<std::vector<double>>& rows) const;
  // Writes the fields the file holds, so that a resumed run keeps the layout it began with.
  void append_snapshot(const State& s) const;
  void set_status(const std::string& status, const std::string& reason) const;
  void write_effect_stats(const nlohmann::json& stats) const;
  // /steps: the step log's summary (scene/step_log.hpp), numbers as attributes, the steps per
  // limiter in subgroups (/steps/limited_by, /steps/stability_limited_by).
  void write_step_stats(const nlohmann::json& summary) const;
  // Drops rows written after a checkpoint, before a resumed run writes them again.
  // Throws h5::Error, before it changes anything, if the file does not hold those rows or their
  // times are not those of a run that reached t (a file damaged by a lost write).
  void truncate(std::size_t series_rows, std::size_t snapshot_rows, double t) const;
  // The same checks, read-only.
  void check_rows(std::size_t series_rows, std::size_t snapshot_rows, double t) const;
  std::size_t series_rows() const;
  std::size_t snapshot_rows() const;
  // ParaView sidecar (DIR/run.xdmf): every snapshot, its stored fields as cell scalars and,
  // with vx and vy, `velocity` as a vector (format: schemas/run-file.md).
  void write_xdmf(const std::string& xdmf_path) const;

  const std::string& path() const { return path_; }

 private:
  void check_rows(hid_t file, std::size_t series_rows, std::size_t snapshot_rows, double t) const;
  std::string path_;
};

// The state's field of a snapshot_field_names() name (vx, vy, p: empty without flow).
const Field& snapshot_field(const State& s, const std::string& name);

}  // namespace amoeba

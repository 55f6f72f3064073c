#pragma once
// What a person saw in finished points (table labels, schemas/sweep.sql): the checks a label
// passes before it is written, the rows, and the labelled set `amoeba labels export` writes
// (schemas/labels.md). Refusals are InputError with one line "FIELD: rule".
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/store/store.hpp"

namespace amoeba::sweep {

// The choice a labeller has when the motion or the contour fits no class or shape.
inline constexpr const char* kUnsure = "unsure";
inline constexpr std::size_t kMaxNoteBytes = 2000;
inline constexpr std::size_t kMaxLabellerBytes = 100;

// The analysis' five classes and seven shapes, each list followed by unsure.
const std::vector<std::string>& label_classes();
const std::vector<std::string>& label_shapes();

struct Label {
  std::string point_id, motility_class, shape, note, labeller;
  std::string labelled_at;  // UTC ISO 8601, set when written
};

// A request body {"point_id", "class", "shape", "note" (optional), "labeller"} as a label,
// with every field's rule checked except that the point exists.
Label label_from_json(const nlohmann::json& body);

// One transaction: the point must be a finished point of this database; the row is written
// with the time now. Throws InputError (nothing written) for a label the rules refuse.
Label add_label(Store& store, Label label);

// Every row, oldest first (empty for a database whose table was never made).
std::vector<Label> read_labels(Store& store);

// The labelled set: every labelled point with its run file, axes and labels (schemas/labels.md).
nlohmann::json export_labels(Store& store, const std::filesystem::path& db);

}  // namespace amoeba::sweep

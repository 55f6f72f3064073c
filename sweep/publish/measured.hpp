#pragma once
// The `measured` generator of `amoeba publish`: one cell of a Markdown table that a bench
// command wrote into results/ (tests/bench/*.sh, the bench binaries), so that a time or a count
// quoted in prose is the one the bench last measured, and `publish --check` fails when the
// bench's table moved and the prose did not.
//   <!-- publish: measured FILE row=ROW column=COLUMN [table=N] [scale=S] [digits=D] [over=ROW2]
//   -->
// FILE is results/FILE.md; ROW is the text of the row's first cell, COLUMN that of the column's
// header, each with its spaces written as '_' and naming exactly one, or a position #K counted
// from 1; N the table of the file, counted from 1 (default 1). The cell is quoted as it
// stands, or, with scale, digits or over, as a number: times S, divided by ROW2's cell of the
// same column, to D significant digits (3), trailing zeros kept.
#include <string>

#include "sweep/publish/generators.hpp"

namespace amoeba::sweep {

std::string measured_cell(const GeneratorArgs& a, PublishData& data);

}  // namespace amoeba::sweep

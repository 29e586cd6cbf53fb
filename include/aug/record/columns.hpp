// SPDX-License-Identifier: MIT
#pragma once
// Named columns of any row type: `Columns<Row>::list` (name, unit, meaning, accessor) is what a
// recorder writes (apps/csv_writer.hpp), for the glider's TraceRow (aug/record/trace.hpp) or any
// other plant's row. Plant-independent.

namespace aug::sim {

/// One column of a trace: what the CSV header, the docs and the plot tool show, and its value.
template <class Row>
struct Column {
  const char* name;
  const char* unit;
  const char* meaning;
  double (*get)(const Row&);
};

/// Columns<Row>::list: the columns of a row type, in file order.
template <class Row>
struct Columns;

}  // namespace aug::sim

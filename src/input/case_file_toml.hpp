#pragma once
// Escape hatch for a table parser that already works on toml++ nodes (e.g. one written
// before the TableReader existed): the raw table behind a reader. Every key of that
// table counts as known, so the caller must reject unknown keys itself; exceptions it
// throws (std::exception) are reported as CaseErrors at the table's line.
#include <toml++/toml.h>

#include "input/case_file.hpp"

namespace thermosed {

// nullptr when the table is absent.
const toml::table* tomlTable(TableReader& reader);

}  // namespace thermosed

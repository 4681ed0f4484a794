// The case-file tables of later features ([[body]], [particles], ...). Each feature keeps
// its parser in its own files and adds one call here, so the table is known before any
// case is read (a self-registering object in a static library could be dropped by the
// linker). See case_file.hpp for how to write a table parser.
#include "io/case_file.hpp"
#include "ibm/body_case_table.hpp"

namespace thermosed {

void registerFeatureCaseTables() {
  ibm::registerBodyCaseTable();  // [[body]], src/ibm/body_case_table.cpp
}

}  // namespace thermosed

#pragma once
// What the report's provenance block says about the run: the command line as typed, the
// build, the date. main() records the command line; report/report_requests.h adds the inputs.
#include "sphereguard/report/provenance.h"

namespace sg::cli {

void recordCommandLine(int argc, char** argv);

// Command line, version (with the commit the build was configured from) and the date now.
report::Provenance runProvenance();

}  // namespace sg::cli

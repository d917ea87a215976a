#!/bin/sh
# The runtime API's reference builds without a warning: every public name of the installed
# headers is documented, and every comment parses. Writes only to a temporary folder.
# Usage: api_docs_test.sh DOXYGEN DOXYFILE
set -eu
doxygen=$1
doxyfile=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if ! { cat "$doxyfile"; echo "OUTPUT_DIRECTORY = $out"; echo "WARN_AS_ERROR = FAIL_ON_WARNINGS"; } | "$doxygen" - >"$out/log" 2>&1; then
  cat "$out/log"
  echo "api_docs_test: Doxygen warned (above): document the public name or fix the comment"
  exit 1
fi
# The pages a controller's author opens first.
for page in index.html classsg_1_1runtime_1_1Controller.html classsg_1_1runtime_1_1ControllerModel.html \
            structsg_1_1runtime_1_1Input.html structsg_1_1runtime_1_1Output.html; do
  if [ ! -s "$out/html/$page" ]; then
    echo "api_docs_test: $page missing from the reference"
    ls "$out/html" | head -40
    exit 1
  fi
done
grep -q "One control tick" "$out/html/controller_8h.html" || {
  echo "api_docs_test: update()'s documentation is not on controller.h's page"
  exit 1
}
echo "api_docs_test: the runtime API's reference builds without a warning"

# Sourced by the benchmark scripts: strict mode, the tools of bin/, a
# scratch directory (removed on exit) as the working directory.
set -eu -o pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
bin=$top/bin
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cd "$T"

#!/usr/bin/env bash
# The build fingerprint (cmake/build_fingerprint.cmake) identifies what decides results and
# nothing else: a copy of the sources without .git (as an image is built) has the tree's
# fingerprint, with the commit of $CGNP_GIT_COMMIT (the Dockerfile's build argument) or none; a change of docs, configs, the coordinator or the tests keeps it; a change of
# an evaluator source, of the build type or of the flags changes it.
#   fingerprint_test.sh SOURCE_DIR
set -euo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
toolchain="GNU 12.2.0 RelWithDebInfo / box2d 2.4.1 / x86_64"
flags="-O2 -g -Wall -Wextra -ffp-contract=off"

# fingerprint DIR [TOOLCHAIN [FLAGS]]: the kBuildFingerprint the script writes for DIR.
fingerprint() {
  cmake -DSOURCE_DIR="$1" -DPROJECT_VERSION=0 -DTEMPLATE="$src/common/util/build_info.h.in" \
        -DOUTPUT="$work/build_info.h" "-DTOOLCHAIN=${2:-$toolchain}" "-DFLAGS=${3:-$flags}" \
        -P "$src/cmake/build_fingerprint.cmake"
  sed -n 's/.*kBuildFingerprint = "\(.*\)";/\1/p' "$work/build_info.h"
}
fail() { echo "FAIL: $*"; exit 1; }

mkdir "$work/copy"
for d in common worker coordinator docs configs tests; do cp -r "$src/$d" "$work/copy/$d"; done
cp "$src/README.md" "$work/copy/"
tree=$(fingerprint "$src")
copy=$(fingerprint "$work/copy")
[ -n "$tree" ] || fail "no fingerprint written"
[ "$tree" = "$copy" ] || fail "a copy without .git has another fingerprint: '$copy', not '$tree'"
grep -q 'kBuildCommit = "unknown-commit"' "$work/build_info.h" || fail "the copy's commit is not unknown-commit"
# The image's build argument: the commit shown, the fingerprint kept.
[ "$(CGNP_GIT_COMMIT=0123456789ab fingerprint "$work/copy")" = "$tree" ] || fail "CGNP_GIT_COMMIT changed the fingerprint"
grep -q 'kBuildCommit = "0123456789ab"' "$work/build_info.h" || fail "the copy's commit is not \$CGNP_GIT_COMMIT"

echo "more words" >> "$work/copy/README.md"
echo "more words" >> "$work/copy/docs/ARCHITECTURE.md"
echo "// a comment" >> "$work/copy/coordinator/trainer.cc"
echo "# a comment" >> "$work/copy/configs/smoke.textproto"
[ "$(fingerprint "$work/copy")" = "$tree" ] || fail "a change of docs, configs or the coordinator split the fingerprint"

[ "$(fingerprint "$work/copy" "GNU 12.2.0 Debug / box2d 2.4.1 / x86_64")" != "$tree" ] || fail "the build type is not in it"
[ "$(fingerprint "$work/copy" "$toolchain" "$flags -ffast-math")" != "$tree" ] || fail "the flags are not in it"
echo "// a comment" >> "$work/copy/worker/sim/platform.h"
[ "$(fingerprint "$work/copy")" != "$tree" ] || fail "a change of the evaluator's sources kept the fingerprint"
echo "fingerprint $tree: kept by docs, configs and coordinator changes, changed by the evaluator, build type and flags"

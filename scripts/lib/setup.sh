# Shared by scripts/test.sh and scripts/train.sh: make sure the Debian packages in
# scripts/packages.txt are installed, and build the project. Source it; do not run it.

CGNP_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

# cgnp_packages [SECTION...]: the packages of those sections of scripts/packages.txt
# (build, test, runtime; every section when none is named), one a line.
cgnp_packages() {
  local line section="" wanted=" $* "
  while read -r line; do
    case "$line" in
      ''|'#'*) continue ;;
      '['*']') section=${line#[}; section=${section%]} ;;
      *) if [ $# = 0 ] || [[ "$wanted" == *" $section "* ]]; then printf '%s\n' "$line"; fi ;;
    esac
  done < "$CGNP_ROOT/scripts/packages.txt"
}

# cgnp_missing_packages [SECTION...]: those of cgnp_packages that dpkg does not report installed.
cgnp_missing_packages() {
  local pkg
  for pkg in $(cgnp_packages "$@"); do
    dpkg-query -W -f='${Status}\n' "$pkg" 2>/dev/null | grep -q '^install ok installed$' \
      || printf '%s\n' "$pkg"
  done
}

# cgnp_ensure_packages [SECTION...]: installs what is missing of those sections (every
# section when none is named; root: one apt-get update, then apt-get install, never
# prompting); otherwise prints the exact command to run and fails.
cgnp_ensure_packages() {
  local missing
  missing=$(cgnp_missing_packages "$@" | tr '\n' ' ')
  [ -z "${missing// /}" ] && return 0
  local cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $missing"
  if [ "$(id -u)" != 0 ]; then
    echo "Missing Debian packages: $missing" >&2
    echo "Install them as root with:" >&2
    echo "  sudo sh -c '$cmd'" >&2
    return 1
  fi
  echo "Installing missing Debian packages: $missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q </dev/null && \
    apt-get install -y -q --no-install-recommends $missing </dev/null
}

# cgnp_build BUILD_DIR [extra cmake args...]: configure (once) and build with every core.
cgnp_build() {
  local dir=$1; shift
  cmake -S "$CGNP_ROOT" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null &&
    cmake --build "$dir" -j "$(nproc)"
}

# Prints the folder of the binaries the scripts run: $CGNP_BIN_DIR as it is (no install, no
# build: the tests run the scripts this way), else build/bin after installing what is
# missing and building.
cgnp_binaries() {
  if [ -n "${CGNP_BIN_DIR:-}" ]; then
    printf '%s\n' "$CGNP_BIN_DIR"
  else
    cgnp_ensure_packages >&2
    cgnp_build "$CGNP_ROOT/build" >/dev/null
    printf '%s\n' "$CGNP_ROOT/build/bin"
  fi
}

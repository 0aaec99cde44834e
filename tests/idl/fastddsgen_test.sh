#!/usr/bin/env bash
# fastddsgen, eProsima Fast DDS's IDL compiler, accepts the project's IDL as it is: no -cs
# (fastddsgen compares identifiers case-insensitively across scopes, so no two may differ
# in case only), it generates the types and their PubSub types, and the protocol version
# constant comes out with the IDL's value. Exit 77 (ctest: skipped) without fastddsgen.
#   fastddsgen_test.sh IDL
set -euo pipefail
idl=$1
if ! command -v fastddsgen >/dev/null; then
  echo "SKIPPED: fastddsgen is not installed (Debian package fastddsgen; scripts/packages.txt, test section)"
  exit 77
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if ! fastddsgen -replace -d "$out" "$idl" >"$out/log" 2>&1 || grep -qi 'error' "$out/log"; then
  cat "$out/log"
  echo "FAIL: fastddsgen (without -cs) rejects $idl"
  exit 1
fi
base=$(basename "$idl" .idl)
for f in "$base.h" "$base.cxx" "${base}PubSubTypes.h" "${base}PubSubTypes.cxx"; do
  [ -s "$out/$f" ] || { cat "$out/log"; echo "FAIL: fastddsgen wrote no $f"; exit 1; }
done
value=$(sed -n 's/^ *const long WIRE_PROTOCOL_VERSION = \([0-9]*\);.*/\1/p' "$idl")
[ -n "$value" ] || { echo "FAIL: no 'const long WIRE_PROTOCOL_VERSION = N;' in $idl"; exit 1; }
grep -q "WIRE_PROTOCOL_VERSION = $value;" "$out/$base.h" ||
  { echo "FAIL: $base.h lacks WIRE_PROTOCOL_VERSION = $value"; exit 1; }
echo "fastddsgen accepts $idl (protocol version $value)"

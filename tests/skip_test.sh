#!/usr/bin/env bash
# Stands in for an optional test that cannot run in this build (its tool was
# not found when CMake configured it): registered all the same, so that the
# count of tests does not change, it says why and exits 77 (CTest's
# SKIP_RETURN_CODE); under COURIER_REQUIRE_ALL=1 (tools/test, CI) it fails,
# since there no skip passes.
#   tests/skip_test.sh NAME REASON
set -euo pipefail
name=$1 reason=$2
if [[ ${COURIER_REQUIRE_ALL:-} == 1 ]]; then
  echo "$name: FAILED: $reason (COURIER_REQUIRE_ALL=1: a skip does not pass)" >&2
  exit 1
fi
echo "$name: SKIPPED: $reason"
exit 77

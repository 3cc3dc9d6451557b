# Sourced by the shell tests. skip REASON: print it and exit 77, which ctest reports as skipped
# (SKIP_RETURN_CODE 77), or exit 1, a failure, when UAVCOSIM_REQUIRE_ALL=1 (CI sets it, .ci/run): a
# machine that lacks what a test needs must not pass the suite with that test unseen.
skip() {
  if [ "${UAVCOSIM_REQUIRE_ALL:-}" = 1 ]; then
    echo "FAIL: UAVCOSIM_REQUIRE_ALL=1 and this test cannot run: $*" >&2
    exit 1
  fi
  echo "SKIP: $*"
  exit 77
}

# Sourced by the e2e shell tests; needs $work.
#   fail MESSAGE...   prints FAIL and the message, exits 1
#   run COMMAND...    runs it with stdout and stderr in $work/log (printed), its exit code in $code,
#                     without set -e stopping at the code
fail() { echo "FAIL: $*"; exit 1; }
run() { set +e; "$@" >"$work/log" 2>&1; code=$?; set -e; cat "$work/log"; }

# Sourced by the e2e shell tests; needs $work.
#   fail MESSAGE...   prints FAIL and the message, exits 1
#   run COMMAND...    runs it with stdout and stderr in $work/log (printed), its exit code in $code,
#                     without set -e stopping at the code
#   store_backend sqlite|postgres [URI_FILE]
#                     sets $uri to a new, empty store: a SQLite file in $work, or a fresh database on
#                     the `postgres` fixture's server (its URI in URI_FILE); q SQL queries it
fail() { echo "FAIL: $*"; exit 1; }
run() { set +e; "$@" >"$work/log" 2>&1; code=$?; set -e; cat "$work/log"; }
store_backend() {
  if [[ $1 == sqlite ]]; then
    uri=$work/results.sqlite
    # A query while a run writes waits for its lock rather than failing with "database is locked".
    q() { sqlite3 -batch -noheader -cmd ".timeout 10000" "$uri" "$1"; }
  else
    local base db
    base=$(cat "$2")
    db=e2e_$$_$RANDOM
    psql "$base" -qAtc "CREATE DATABASE $db"
    uri=${base%/*}/$db
    q() { psql "$uri" -qAtc "$1"; }
  fi
}

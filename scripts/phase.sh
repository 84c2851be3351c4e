# Sourced by the scripts: `phase NAME COMMAND...` runs COMMAND and says how long it took,
# on stderr and, when RESCUE_PHASE_LOG names a file, as a line "SECONDS NAME" in it
# (.ci/run prints them all at the end). The command's exit status is kept.
phase() {
  local name=$1 start=$SECONDS status=0
  shift
  "$@" || status=$?
  local took=$((SECONDS - start))
  echo "phase: $name: ${took} s$([ $status -ne 0 ] && echo " (FAILED, status $status)")" >&2
  if [ -n "${RESCUE_PHASE_LOG:-}" ]; then echo "$took $name" >>"$RESCUE_PHASE_LOG"; fi
  return $status
}

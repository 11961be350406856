#!/usr/bin/env bash
# Runs a test command under the Vulkan validation layer and fails it on any message the layer gave in
# any process the command started (a run's workers, calibrate, render, a browser test's runs).
# Usage: validated.sh [--no-device] -- COMMAND...
#   --no-device   the command may end without creating a Vulkan instance (a run refused before it
#                 renders); without it, a command under which no instance ran the layer fails, so that
#                 a machine without the layer installed cannot pass the check unchecked.
# Each instance appends "instance pid=P errors=E warnings=W" and its first messages to
# $SHADOWBENCH_VALIDATION_LOG when it ends (renderer/src/vk/device.cpp). A process killed on purpose
# (the isolation test's crash and hang) writes nothing, which is not counted against the command.
set -u
need_device=1
if [[ ${1:-} == --no-device ]]; then need_device=0; shift; fi
[[ ${1:-} == -- ]] && shift
log=$(mktemp "${TMPDIR:-/tmp}/shadowbench-validation.XXXXXX")
trap 'rm -f "$log"' EXIT
SHADOWBENCH_VALIDATION=1 SHADOWBENCH_VALIDATION_LOG=$log "$@"
code=$?
instances=$(grep -c '^instance ' "$log")
dirty=$(grep -Ec '^instance .*(errors=[1-9]|warnings=[1-9])' "$log")
if [[ $dirty -gt 0 ]]; then
  echo "FAIL (validated.sh): $dirty of $instances Vulkan instances had validation messages:"
  head -n 80 "$log"
  exit 1
fi
if [[ $need_device -eq 1 && $instances -eq 0 ]]; then
  echo "FAIL (validated.sh): no Vulkan instance ran under the validation layer (is vulkan-validationlayers installed?)"
  exit 1
fi
echo "validated.sh: $instances Vulkan instances, 0 validation messages"
exit "$code"

# shellcheck shell=bash disable=SC2034 # tool_env is used by the sourcing script
# Sourced by the command-line tests: "${tool_env[@]}" goes before each run of the program under
# test. Under the sanitizers (scripts/sanitize.sh) Mesa's drivers must stay loaded until
# LeakSanitizer runs at the program's exit, so they are preloaded, but into the program alone,
# through TERRAIN_TEST_PRELOAD: preloaded into this shell and every helper it starts (python3,
# cmp, mktemp) they took over half of the tests' time.
tool_env=(env)
if [[ -n ${TERRAIN_TEST_PRELOAD:-} ]]; then
    tool_env=(env "LD_PRELOAD=$TERRAIN_TEST_PRELOAD")
fi

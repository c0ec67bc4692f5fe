# shellcheck shell=bash
# Where the third-party datasets are (never copied into the repo: docs/datasets.md), for the bench scripts.
# Sourced from the repository root: `. scripts/datasets-dir.sh; dir=$(lf_datasets_dir [BUNDLED])`.
# LF_DATASETS when set (it must exist); else BUNDLED (a bench bundle's copy) when given and present; else the
# checkout's ../shared/datasets (as the tests' LF_SHARED_DATASETS); else ../shared/datasets beside the main
# checkout of a git worktree (a worktree elsewhere has no ../shared); else shared/datasets (the device
# tool's copy of shared/). Prints the folder, or nothing with a message on stderr naming every place tried.
lf_datasets_dir() {
    if [ -n "${LF_DATASETS:-}" ]; then
        if [ -d "$LF_DATASETS" ]; then echo "$LF_DATASETS"; return 0; fi
        echo "datasets: LF_DATASETS=$LF_DATASETS is not a folder" >&2
        return 1
    fi
    local tried=() candidates=()
    if [ -n "${1:-}" ]; then candidates+=("$1"); fi
    candidates+=("../shared/datasets")
    local common
    if common=$(git rev-parse --path-format=absolute --git-common-dir 2> /dev/null); then
        candidates+=("$(dirname "$common")/../shared/datasets")
    fi
    candidates+=("shared/datasets")
    local d
    for d in "${candidates[@]}"; do
        if [ -d "$d" ]; then echo "$d"; return 0; fi
        tried+=("$d")
    done
    echo "datasets: none found (tried ${tried[*]}); set LF_DATASETS=/path/to/datasets" >&2
    return 1
}

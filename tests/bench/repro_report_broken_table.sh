#!/usr/bin/env bash
# repro_report on a sweep table that lacks a column: exit status 1 and one line that names the
# file and the column (the reader's message), not an abort.
# Usage: repro_report_broken_table.sh REPRO_REPORT DATA_DIR
set -u
err=$("$1" "$2/figures/broken" 2>&1 >/dev/null)
rc=$?
echo "exit $rc: $err"
[ "$rc" -eq 1 ] || exit 1
[[ "$err" == "repro_report: "*"broken/shear.csv: no column 'sigma_xy'"* ]] || exit 1

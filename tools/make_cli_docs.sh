#!/usr/bin/env bash
# Regenerate docs/cli.md, docs/configure.md and docs/provisioning.md from real runs against a simulated bench.
#   bash tools/make_cli_docs.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export DXL_BACKUP_DIR=backups DXL_PORT=sim://bench.yaml COLUMNS=100 NO_COLOR=1
run() { echo '```'; echo "\$ $*"; eval "$@" 2>&1 || true; echo '```'; echo; }
bench() {
  printf 'servos:\n  - {id: 1, model: XM430-W350, baud: 57600, values: {Torque Enable: 1}}\n  - {id: 2, model: XL430-W250, baud: 57600}\n  - {id: 3, model: XM430-W350, baud: 1000000}\n' > bench.yaml
}
bench
source "$root/tools/cli_docs_body.sh" > "$root/docs/cli.md"
bench
source "$root/tools/configure_docs_body.sh" > "$root/docs/configure.md"
source "$root/tools/provisioning_docs_body.sh" > "$root/docs/provisioning.md"

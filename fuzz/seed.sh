#!/usr/bin/env bash
# Seeds fuzz/corpus/<target>/. Safe to run again (files are overwritten with
# the same content); nothing here is committed (fuzz/corpus is git-ignored).
#
# - The codec targets (message_decode, pack_decode, round_trip, extension): the
#   wire bytes (`hex`) of every line of tests/data/reference_dev.jsonl, one
#   file per distinct input, named by its SHA-1 as libFuzzer names corpus files.
# - The transport and capture targets (transport_ble, transport_wifi,
#   transport_radiotap, transport_sniffer, capture_reader): frames and capture
#   files built by the crate's own frame builders (`examples/fuzz_seeds.rs`),
#   plus the shared capture(s) and their frames if present
#   ($RIDX_SHARED/captures, default ../shared next to the repository).
#
# Usage: fuzz/seed.sh [target...]   (default: every target)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
vectors="$here/../tests/data/reference_dev.jsonl"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(message_decode pack_decode round_trip extension
    transport_ble transport_wifi transport_radiotap transport_sniffer transport_hci capture_reader)
built=0
for target in "${targets[@]}"; do
    case "$target" in
    transport_* | capture_reader)
        if [ "$built" -eq 0 ]; then
            built=1
            shared="${RIDX_SHARED:-$here/../../shared}/captures"
            captures=()
            if [ -d "$shared" ]; then
                mapfile -t captures < <(find "$shared" -maxdepth 1 -name '*.pcap*' | sort)
            fi
            echo "== frame seeds from examples/fuzz_seeds.rs (${#captures[@]} shared capture(s))"
            (cd "$here/.." && cargo run --quiet -p ridx --example fuzz_seeds --features capture -- \
                "$here/corpus" "${captures[@]}")
        fi
        continue
        ;;
    esac
    python3 - "$vectors" "$here/corpus/$target" <<'PY'
import hashlib, json, os, sys
vectors, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
seen = set()
for line in open(vectors):
    data = bytes.fromhex(json.loads(line).get("hex", ""))
    name = hashlib.sha1(data).hexdigest()
    if data and name not in seen:
        seen.add(name)
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)
print(f"{out}: {len(seen)} seed inputs")
PY
done

#!/usr/bin/env bash
# Regenerates the parts of the config reference that come from the schema: the generated tables of
# docs/CONFIG.md, and configs/default.yaml's sections after `simulation` (as `check-config --annotate` prints
# them; the sensor and simulation sections are hand-annotated with examples and stay as they are, so a changed
# key there is edited by hand). Run after adding or changing a config key;
# tests/io/config_test.cpp fails while they are out of date.
# Usage: scripts/regen_config_reference.sh [BUILD_DIR]   (default build/)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN="${1:-build}/app/shipnav"
[ -x "$BIN" ] || { echo "regen_config_reference: $BIN not built" >&2; exit 1; }

"$BIN" check-config --annotate > configs/default.yaml.generated
/usr/bin/python3 - <<'PY'
import re
cur = open("configs/default.yaml").read()
gen = open("configs/default.yaml.generated").read()
def sections(text):
    # top-level "name:" blocks with the comment lines right above them
    out, lines, i = {}, text.split("\n"), 0
    starts = [j for j, l in enumerate(lines) if re.match(r"^[a-z_]+:", l)]
    for n, j in enumerate(starts):
        k = j
        while k > 0 and lines[k - 1].startswith("#"):
            k -= 1
        end = starts[n + 1] if n + 1 < len(starts) else len(lines)
        while end > j + 1 and (lines[end - 1].startswith("#") or lines[end - 1] == ""):
            end -= 1
        out[lines[j].split(":")[0]] = "\n".join(lines[k:end])
    return out
# The sensor and simulation sections are annotated by hand (examples, commented alternatives); every later
# section is replaced by its generated text.
HAND = ["schema_version", "imu", "gnss", "gyrocompass", "speed_log", "simulation"]
have = sections(cur)
head = cur[: cur.index(have["schema_version"])]
out = [have[n] for n in HAND if n in have]
out += [block for name, block in sections(gen).items() if name not in HAND]
open("configs/default.yaml", "w").write(head + "\n\n".join(out) + "\n")
PY
rm -f configs/default.yaml.generated

tables=$("$BIN" check-config --schema-markdown; echo x)
tables=${tables%x}
/usr/bin/python3 - "$tables" <<'PY'
import sys
path = "docs/CONFIG.md"
doc = open(path).read()
begin = "<!-- BEGIN GENERATED: schema_markdown() -->\n"
end = "<!-- END GENERATED -->"
b = doc.index(begin) + len(begin)
e = doc.index(end)
open(path + ".tmp", "w").write(doc[:b] + sys.argv[1] + doc[e:])
PY
mv docs/CONFIG.md.tmp docs/CONFIG.md
echo "regenerated configs/default.yaml and docs/CONFIG.md"

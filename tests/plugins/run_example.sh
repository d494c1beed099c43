#!/bin/sh
# End-to-end check of the plugin workflow of docs/PLUGINS.md against an installed tree:
# install the framework to a fresh prefix (and move it), build examples/plugin as an outside project with
# find_package(usvtrack), run its controller and its disturbance with the installed CLI, check the runs;
# build examples/embedding against the prefix and the build tree and check it against usvtrack run.
# usage: run_example.sh BUILD_DIR SOURCE_DIR [CXX_COMPILER] [sanitized]
set -eu
build=$1
source=$2
cxx=${3:-c++}
work=$(mktemp -d "${TMPDIR:-/tmp}/usvtrack-plugin-example.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

# Runs a step quietly; on failure shows its output and stops.
step() {
  log=$work/$1.log
  shift
  "$@" > "$log" 2>&1 || { echo "failed: $*"; cat "$log"; exit 1; }
}

# Installed to one folder and then moved: nothing of the package may depend on where it was installed.
step install cmake --install "$build" --prefix "$work/staging"
mv "$work/staging" "$prefix"
# The installed CLI must use the installed libraries (both layers), not the build tree's.
libraries=""
for name in libusvtrack_simulation libusvtrack_studies; do
  library=$(ldd "$prefix/bin/usvtrack" | awk -v n="$name.so" 'index($1, n) == 1 { print $3 }')
  case $(readlink -f "$library") in
    "$(readlink -f "$prefix")"/*) libraries="$libraries $(readlink -f "$library")" ;;
    *) echo "the installed usvtrack loads '$library' for $name, not the installed library"; exit 1 ;;
  esac
done

# The installed package stands on its own: its configs and plotting scripts under share/usvtrack,
# found from the executable, and no path of this source tree compiled into the program or the
# library (its read-only data is searched; debug information may name sources and is not data).
for f in configs/reproduce.ini configs/paper-5.1.ini configs/paper-5.2.ini scripts/plot.py scripts/plot_claims.py \
         scripts/plot_work_precision.py docs/OUTPUTS.md; do
  [ -f "$prefix/share/usvtrack/$f" ] || { echo "not installed: share/usvtrack/$f"; exit 1; }
done
step version "$prefix/bin/usvtrack" --version
grep -qx "data: $(readlink -f "$prefix")/share/usvtrack" "$work/version.log" \
  || { echo "the installed usvtrack does not find its data under the prefix:"; cat "$work/version.log"; exit 1; }
# (Not under the sanitizers: UBSan's diagnostics keep each source file's path as data.)
if [ "${4:-}" != "sanitized" ]; then
  for binary in "$prefix/bin/usvtrack" $libraries; do
    if readelf -p .rodata "$binary" | grep -qF "$(readlink -f "$source")"; then
      echo "$binary holds the path of the source tree"; exit 1
    fi
  done
fi
# Run from another folder, with nothing but the prefix: verify draws its figures with the
# installed plot_claims.py, and reproduce (Release builds only: it is 106 runs) reads the
# installed plan and configs.
(cd "$work" && step verify "$prefix/bin/usvtrack" verify --config "$prefix/share/usvtrack/configs/paper-5.1.ini" \
  --set simulation.duration=1.5 --out "$work/verify")
python3 - "$work/verify/claims.json" <<'PY'
import json, sys
facts = json.load(open(sys.argv[1]))
status = facts.get("figures", "")
if not status.startswith("written"):
    print("verify from the prefix did not draw its figures: %r" % status); sys.exit(1)
PY
if [ "${4:-}" != "sanitized" ]; then
  (cd "$work" && step reproduce "$prefix/bin/usvtrack" reproduce --no-figures --quiet --out "$work/reproduce")
  grep -q "Table 2" "$work/reproduce/REPORT.md" || { echo "reproduce from the prefix wrote no Table 2"; exit 1; }
fi

step configure cmake -S "$source/examples/plugin" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx"
grep -q "^usvtrack_DIR:PATH=$prefix/" "$work/build/CMakeCache.txt" \
  || { echo "find_package(usvtrack) did not use the installed package"; grep usvtrack_DIR "$work/build/CMakeCache.txt"; exit 1; }
step build cmake --build "$work/build" -j2
plugin=$work/build/libpd_controller.so

step list "$prefix/bin/usvtrack" list --plugin "$plugin"
grep -q "^  pd " "$work/list.log" || { echo "usvtrack list does not show the plugin's controller"; cat "$work/list.log"; exit 1; }
step keys "$prefix/bin/usvtrack" keys --plugin "$plugin"
grep -q "^pd.kp = " "$work/keys.log" || { echo "usvtrack keys does not show pd.kp"; exit 1; }

step run "$prefix/bin/usvtrack" run --plugin "$plugin" --controller pd --config "$source/configs/paper-5.1.ini" \
  --set simulation.duration=5 --set simulation.convergence_tolerance=0.01 --out "$work/out"
cat "$work/run.log"

python3 - "$work/out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
m = s["metrics"]
problems = []
if s["controller"] != "pd": problems.append("controller is %r, not 'pd'" % s["controller"])
if s["status"] != "completed": problems.append("status is %r" % s["status"])
# PD with Kp = 25, Kd = 10 (double pole at -5 1/s): from |eta_e(0)| of about 2.2 m the error
# must fall below 0.01 on every axis well inside the 5 s run and stay there.
if not m["converged"]: problems.append("the tracking error did not converge to 0.01")
elif m["convergence_time_overall"] > 4.0: problems.append("converged only at t = %g s" % m["convergence_time_overall"])
if s["controller_parameters"].get("kp") != [25, 25, 25]: problems.append("kp not reported as 25, 25, 25")
# The report is the parameter struct's (parameter_report): every key of [pd] the run resolved, by name.
for key, text in s["scenario"].items():
    if key.startswith("pd.") and text and key[3:] not in s["controller_parameters"]:
        problems.append("controller_parameters lacks %s" % key[3:])
if problems:
    print("\n".join(problems)); sys.exit(1)
print("pd plugin: completed, converged at t = %.3f s, IAE = %s" % (m["convergence_time_overall"], m["iae"]))
PY

# The actuators the framework gives every ControlInput (plugin ABI 2) reach the plugin: under a
# 5 N / 5 N / 2 N m saturation the force the plugin is told the actuators deliver is the applied
# force of the time series, and with integral action and back-calculation the run still tracks.
step saturated "$prefix/bin/usvtrack" run --plugin "$plugin" --controller pd --config "$source/configs/paper-5.1.ini" \
  --set simulation.duration=20 --set saturation.enabled=true --set saturation.limits=5,5,2 \
  --set pd.ki=2,2,2 --set pd.anti_windup=back_calculation --out "$work/saturated"
python3 - "$work/saturated" <<'PY'
import csv, json, sys
folder = sys.argv[1]
s = json.load(open(folder + "/summary.json"))
rows = list(csv.DictReader(open(folder + "/timeseries.csv")))
problems = []
if s["status"] != "completed": problems.append("saturated run: status %r" % s["status"])
worst = max(abs(float(r["ctrl_applied_" + a]) - float(r["tau_" + a])) for r in rows for a in "XYN")
if worst > 1e-9: problems.append("the plugin saw another applied force than the loop's (off by %g N)" % worst)
if max(abs(float(r["tau_X"])) for r in rows) > 5.0: problems.append("the applied surge force exceeds 5 N")
if max(abs(float(r["tau_cmd_X"])) for r in rows) <= 5.0: problems.append("the command never saturated")
if s["controller_parameters"].get("anti_windup") != "back_calculation": problems.append("anti_windup not reported")
if problems:
    print("\n".join(problems)); sys.exit(1)
print("pd plugin under saturation: the ActuatorView matches the applied force; IAE = %s" % s["metrics"]["iae"])
PY

# The second kind: the example disturbance, a uniform current (examples/plugin/current_disturbance.cpp),
# loaded alone and run with the default controller. A current of 0.5 m/s toward +y (90 deg) on a drag
# of 10 N s/m per axis pushes with 5 N toward +y in the earth frame; once the vessel tracks, its
# thrusters must hold against it, so the applied force, turned into the earth frame, moves by -5 N in
# y against the same run without the current.
current=$work/build/libcurrent_disturbance.so
step list_current "$prefix/bin/usvtrack" list --plugin "$current"
grep -q "^  current " "$work/list_current.log" || { echo "usvtrack list does not show the plugin's disturbance"; cat "$work/list_current.log"; exit 1; }
step keys_current "$prefix/bin/usvtrack" keys --plugin "$current"
grep -q "^current.speed = " "$work/keys_current.log" || { echo "usvtrack keys does not show current.speed"; exit 1; }
common="--config $source/configs/paper-5.1.ini --set simulation.duration=30 --set vessel.uncertainty=none"
# shellcheck disable=SC2086 # $common is a list of words
step calm "$prefix/bin/usvtrack" run --plugin "$current" $common --set disturbance.type=none --out "$work/calm"
# shellcheck disable=SC2086
step current "$prefix/bin/usvtrack" run --plugin "$current" $common --set disturbance.type=current \
  --set current.speed=0.5 --set current.direction=90 --set current.drag=10,10,0 --out "$work/current"
# The PD law of the other plugin has no integral action (Ki = 0): the current leaves it a steady
# error toward +y, where without the current it tracks to within the band.
# shellcheck disable=SC2086
step pd_calm "$prefix/bin/usvtrack" run --plugin "$plugin" --plugin "$current" --controller pd $common \
  --set disturbance.type=none --out "$work/pd_calm"
# shellcheck disable=SC2086
step pd_current "$prefix/bin/usvtrack" run --plugin "$plugin" --plugin "$current" --controller pd $common \
  --set disturbance.type=current --set current.speed=0.5 --set current.direction=90 --set current.drag=10,10,0 \
  --out "$work/pd_current"
python3 - "$work" <<'PY'
import csv, json, math, sys
work = sys.argv[1]
def rows(folder):
    s = json.load(open(work + "/" + folder + "/summary.json"))
    if s["status"] != "completed": sys.exit("%s: status %r" % (folder, s["status"]))
    return [r for r in csv.DictReader(open(work + "/" + folder + "/timeseries.csv")) if float(r["t"]) >= 20.0]
def mean(values): return sum(values) / len(values)
def earth(r, prefix):  # R(psi) [X, Y] of a body-frame force
    c, s = math.cos(float(r["psi"])), math.sin(float(r["psi"]))
    fx, fy = float(r[prefix + "X"]), float(r[prefix + "Y"])
    return c * fx - s * fy, s * fx + c * fy
problems = []
calm, current = rows("calm"), rows("current")
load = [earth(r, "d_") for r in current]
if max(abs(x) + abs(y - 5.0) for x, y in load) > 1e-6: problems.append("the current's load is not 5 N toward +y")
shift = [mean([earth(r, "tau_")[i] for r in current]) - mean([earth(r, "tau_")[i] for r in calm]) for i in (0, 1)]
if abs(shift[1] + 5.0) > 0.5 or abs(shift[0]) > 0.5:
    problems.append("the applied force moved by (%.3f, %.3f) N, not by about (0, -5) N" % tuple(shift))
pd_calm, pd_current = rows("pd_calm"), rows("pd_current")
offset = mean([float(r["e_y"]) for r in pd_current]) - mean([float(r["e_y"]) for r in pd_calm])
# A force F on a PD loop of gain Kp = 25 1/s^2 and mass about 25.8 to 33.8 kg: |e| of F / (m Kp), 6 to 8 mm.
if not 0.004 < offset < 0.012: problems.append("the PD law's mean y error moved by %.4f m, not by 4 to 12 mm toward +y" % offset)
if problems:
    print("\n".join(problems)); sys.exit(1)
print("current plugin: load 5 N toward +y, applied force moved by (%.2f, %.2f) N, PD y error moved by %.1f mm"
      % (shift[0], shift[1], 1000 * offset))
PY

# The layering: a plugin needs the simulation library and nothing of the application.
for module in "$work/build/libpd_controller.so" "$work/build/libcurrent_disturbance.so"; do
  readelf -d "$module" | grep -q "NEEDED.*libusvtrack_simulation" || { echo "$module does not link the simulation library"; exit 1; }
  if readelf -d "$module" | grep -q "NEEDED.*libusvtrack_studies"; then echo "$module links the application library"; exit 1; fi
done

# A program that embeds the simulator (examples/embedding) links the simulation library alone,
# built against the installed package and against the build tree; the Table 2 IAE and ITAE it
# computes from the registries are those of `usvtrack run` on configs/paper-5.1.ini.
# A program linking sanitized libraries must be sanitized itself (the ASan runtime comes first).
embed_flags=""
if [ "${4:-}" = "sanitized" ]; then embed_flags="-fsanitize=address,undefined -fno-omit-frame-pointer"; fi
step embed_configure cmake -S "$source/examples/embedding" -B "$work/embed" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$embed_flags"
step embed_build cmake --build "$work/embed" -j2
step embed_tree_configure cmake -S "$source/examples/embedding" -B "$work/embed_tree" -DCMAKE_PREFIX_PATH="$build" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$embed_flags"
grep -q "^usvtrack_DIR:PATH=$build" "$work/embed_tree/CMakeCache.txt" \
  || { echo "find_package(usvtrack) did not use the build tree"; grep usvtrack_DIR "$work/embed_tree/CMakeCache.txt"; exit 1; }
step embed_tree_build cmake --build "$work/embed_tree" -j2
for program in "$work/embed/track_epicycle" "$work/embed_tree/track_epicycle"; do
  if readelf -d "$program" | grep -q "NEEDED.*libusvtrack_studies"; then echo "$program links the application library"; exit 1; fi
done
step embed_run "$work/embed/track_epicycle"
step embed_tree_run "$work/embed_tree/track_epicycle"
step table2 "$prefix/bin/usvtrack" run --config "$prefix/share/usvtrack/configs/paper-5.1.ini" --set output.timeseries=false --out "$work/table2"
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
m = json.load(open(work + "/table2/summary.json"))["metrics"]
problems = []
for log in ("embed_run", "embed_tree_run"):
    lines = dict(l.split(" = ", 1) for l in open("%s/%s.log" % (work, log)) if " = " in l and not l.startswith("event"))
    for name in ("iae", "itae"):
        mine = [float(x) for x in lines[name].split()]
        for a, b in zip(mine, m[name]):
            if abs(a - b) > 1e-9 * max(1.0, abs(b)):
                problems.append("%s: %s %r differs from usvtrack run's %r" % (log, name, mine, m[name]))
if problems:
    print("\n".join(problems)); sys.exit(1)
print("embedded simulator: IAE %s and ITAE %s, as usvtrack run" % (m["iae"], m["itae"]))
PY

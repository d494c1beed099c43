#!/bin/sh
# End-to-end check of the plugin workflow of docs/PLUGINS.md against an installed tree:
# install the framework to a fresh prefix, build examples/plugin as an outside project with
# find_package(usvtrack), run its controller with the installed CLI, check the run.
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

step install cmake --install "$build" --prefix "$prefix"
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
for binary in "$prefix/bin/usvtrack" $libraries; do
  if readelf -p .rodata "$binary" | grep -qF "$(readlink -f "$source")"; then
    echo "$binary holds the path of the source tree"; exit 1
  fi
done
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

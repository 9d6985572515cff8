#!/usr/bin/env bash
# Reruns the validation of the SPH engine and rewrites the tables of docs/validation.md in
# place, between the markers <!-- validate:NAME --> and <!-- /validate -->, so that the
# figures there are the code's.
#
#   scripts/validate.sh --quick           the coarse CI table (deterministic; about 15 s)
#   scripts/validate.sh --full            the homogeneous engine's tables (analytic checks,
#                                         calibration, resolution, L-box and J-ring, speed):
#                                         15-20 min
#   scripts/validate.sh --heterogeneous   the tables of aggregates and fibres as particles:
#                                         about 17 min
#   scripts/validate.sh --tables          the engine's shipped tables against the thesis's, the
#                                         surrogate's leave-one-out errors and design --verify
#                                         on one mix per grade 35-100 MPa: about 10 min
#   scripts/validate.sh --quick --check   regenerate into a temporary copy and fail (exit 1,
#                                         with the diff) if the committed file differs
#
# Options: --keep DIR keeps the JSON and test output in DIR; --reuse DIR rewrites the tables
# from such a DIR without running anything. Environment: SCCMIX (the executable, default
# build/app/sccmix), SIM_TESTS (the engine's test binary, default
# build/tests/sim/sccmix_sim_tests; --full only), OMP_NUM_THREADS (default: all cores),
# VALIDATE_COARSE_THREADS (threads of the coarse runs, default 1: their figures are the same on
# any number, and one thread does not wait at every barrier for a core that a loaded machine
# has given to another process). Needs bash and python3. A temporary project database is
# used, never ./sccmix.db.
set -euo pipefail

# The whole script is one function, read before it runs: editing the file during a long
# --full run does not change the running one.
main() {

cd "$(dirname "$0")/.."
ROOT=$(pwd)
DOC="$ROOT/docs/validation.md"
SCCMIX=${SCCMIX:-build/app/sccmix}
SIM_TESTS=${SIM_TESTS:-build/tests/sim/sccmix_sim_tests}

usage() { sed -n '2,22p' "$0" | sed 's/^# \{0,1\}//'; }

level=""
check=0
keep=""
reuse=""
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) level=quick ;;
    --full) level=full ;;
    --heterogeneous) level=heterogeneous ;;
    --tables) level=tables ;;
    --check) check=1 ;;
    --keep) keep=${2:?--keep needs a directory}; shift ;;
    --reuse) reuse=${2:?--reuse needs a directory}; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "validate.sh: unknown option '$1'" >&2; usage >&2; exit 2 ;;
  esac
  shift
done
[ -n "$level" ] || { echo "validate.sh: give --quick, --full, --heterogeneous or --tables" >&2; usage >&2; exit 2; }
command -v python3 >/dev/null || { echo "validate.sh: python3 is needed" >&2; exit 3; }
[ -n "$reuse" ] || [ -x "$SCCMIX" ] || { echo "validate.sh: no executable '$SCCMIX' (build first, or set SCCMIX)" >&2; exit 3; }
[ -f "$DOC" ] || { echo "validate.sh: no $DOC" >&2; exit 3; }
if [ -z "$reuse" ]; then
  SCCMIX=$(cd "$(dirname "$SCCMIX")" && pwd)/$(basename "$SCCMIX")
fi
if [ "$level" = full ] && [ -z "$reuse" ]; then
  [ -x "$SIM_TESTS" ] || { echo "validate.sh: no test binary '$SIM_TESTS' (build the tests, or set SIM_TESTS)" >&2; exit 3; }
  SIM_TESTS=$(cd "$(dirname "$SIM_TESTS")" && pwd)/$(basename "$SIM_TESTS")
fi
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-$(nproc)}

if [ -n "$reuse" ]; then
  WORK=$(cd "$reuse" && pwd)
elif [ -n "$keep" ]; then
  mkdir -p "$keep"
  WORK=$(cd "$keep" && pwd)
else
  WORK=$(mktemp -d)
  trap 'rm -rf "$WORK"' EXIT
fi

start_all=$SECONDS

# cli NAME DB ARGS...: sccmix ARGS --json into $WORK/NAME.json (database $WORK/DB.db); wall,
# user and system seconds into $WORK/NAME.time
cli() {
  local name=$1 db=$2
  shift 2
  if [ -n "$reuse" ]; then
    [ -s "$WORK/$name.json" ] || { echo "validate: no $WORK/$name.json to reuse" >&2; exit 3; }
    return 0
  fi
  local t0=$SECONDS
  local TIMEFORMAT='%R %U %S'  # wall, user and system seconds, into $WORK/$name.time
  echo "validate: sccmix $* --json" >&2
  if ! { time "$SCCMIX" --data-dir "$ROOT/data" --db "$WORK/$db.db" -q "$@" --json \
      >"$WORK/$name.json" 2>"$WORK/$name.err"; } 2>"$WORK/$name.time"; then
    echo "validate: '$name' failed:" >&2
    tail -n 20 "$WORK/$name.err" >&2
    exit 1
  fi
  echo "validate:   $((SECONDS - t0)) s" >&2
}

# run NAME DB ARGS...: cli NAME DB simulate ARGS
run() {
  local name=$1 db=$2
  shift 2
  cli "$name" "$db" simulate "$@"
}

# --- the coarse CI runs (both levels) -----------------------------------------------------
coarse_threads=${VALIDATE_COARSE_THREADS:-1}
OMP_NUM_THREADS=$coarse_threads run coarse_slump coarse slump mix4 --particles 3000 --until 1.0
OMP_NUM_THREADS=$coarse_threads run coarse_jring coarse jring mix4 --particles 3000 --until 0.8
OMP_NUM_THREADS=$coarse_threads run coarse_lbox coarse lbox mix4 --particles 4000 --until 0.8

if [ "$level" = full ]; then
  # --- analytic checks: the engine's verification tests --------------------------------
  filter='Hydrostatic.*:Poiseuille.*:TaylorGreen.*:DamBreak.*:EllipticalDrop.FollowsAnalytic*'
  filter+=':Spread.RousselCoussotFinalSpread:FallingFilm.*'
  echo "validate: $(basename "$SIM_TESTS") --gtest_filter='$filter'" >&2
  t0=$SECONDS
  [ -n "$reuse" ] || "$SIM_TESTS" --gtest_filter="$filter" >"$WORK/analytic.txt" 2>&1 || true
  echo "validate:   $((SECONDS - t0)) s" >&2

  # --- Mix 4 at the default resolution: slump to its stop (or 30 s), then the J-ring in
  #     the same database (SF - SF_J takes the stored slump spread), the L-box
  run slump mix4 slump mix4
  run jring mix4 jring mix4
  run lbox mix4 lbox mix4 --bars 3

  # --- calibration: the plate's friction layer around its 30 mm, to 2.6 s --------------
  run slump_layer28 res slump mix4 --until 2.6 --friction-layer-mm 28
  run slump_layer32 res slump mix4 --until 2.6 --friction-layer-mm 32

  # --- resolution ------------------------------------------------------------------------
  run slump_11790 res slump mix4 --particles 11790 --until 2.6
  run slump_23581 res slump mix4 --particles 23581 --until 2.6
  run slump_47162 res slump mix4 --particles 47162 --until 2.6
  run lbox_29784 res lbox mix4 --bars 3 --particles 29784
fi

if [ "$level" = heterogeneous ]; then
  # --- aggregates (Mix 4's split) and fibres (Mix 6, Mix 8) as particles ----------------
  run het_slump_mix4 het slump mix4 --aggregates --until 4
  run het_slump_mix4_seed2 het slump mix4 --aggregates --until 4 --seed 2
  run het_slump_mix4_half het slump mix4 --aggregates --until 4 --particles 11790
  run het_slump_mix4_double het slump mix4 --aggregates --until 4 --particles 47162
  run het_jring_mix4 het jring mix4 --aggregates --until 4
  run het_lbox_mix4 het lbox mix4 --bars 3 --aggregates
  run het_slump_mix6 het slump mix6 --aggregates --until 4
  run het_slump_mix8 het slump mix8 --until 4
  run het_slump_mix8_half het slump mix8 --particles 11790 --until 4
  run het_lbox_mix8 het lbox mix8 --bars 2 --until 8
  # the cone's diametrical section at time 0 (the Buffon count of an isotropic suspension)
  if [ -z "$reuse" ]; then
    id=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["run_id"])' "$WORK/het_slump_mix8.json")
    "$SCCMIX" --data-dir "$ROOT/data" --db "$WORK/het.db" -q fibres section "$id" --plane y=0 --time 0 \
      --json >"$WORK/het_section0.json"
  fi
fi

if [ "$level" = tables ]; then
  # --- the shipped engine tables (scripts/build-tables.sh), read as they are -------------
  [ -n "$reuse" ] || cp "$ROOT/data/tables/engine_mix4.json" "$ROOT/data/tables/thesis_mix4.json" "$WORK/"
  cli fit_mix4 tab tables fit engine_mix4 --model all
  cli fit_grid tab tables fit engine_grid
  cli fit_both tab tables fit engine_mix4 engine_grid
  cli fit_thesis tab tables fit thesis_mix4 --model all
  # --- design --verify: one mix per grade, at the grade's viscosity; a flow target -------
  for g in 35 45 60 80 100; do
    cli "verify_$g" tab design --grade "$g" --count 1 --verify
  done
  cli verify_t500 tab design --grade 80 --t500 2.5 --verify
fi

total=$((SECONDS - start_all))
if [ -z "$reuse" ]; then
  echo "$total" >"$WORK/$level.seconds"
elif [ -s "$WORK/$level.seconds" ]; then
  total=$(cat "$WORK/$level.seconds")
fi

# --- rewrite the tables ---------------------------------------------------------------------
target="$DOC"
if [ "$check" = 1 ]; then
  target="$WORK/validation.md"
  cp "$DOC" "$target"
fi

python3 - "$WORK" "$level" "$target" "$OMP_NUM_THREADS" "$total" <<'PY'
import json, math, os, re, sys

work, level, target, threads, total = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5])


def load(name):
    with open(os.path.join(work, name + ".json")) as f:
        return json.load(f)


def sig(x, unit=""):
    """4 significant digits (trailing zeros kept), '-' for null."""
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    x = float(x)
    if x == 0:
        s = "0"
    elif abs(x) >= 1e4:
        e = int(math.floor(math.log10(abs(x))))
        s = "%.3fe%d" % (x / 10 ** e, e)
    else:
        s = "%#.4g" % x
        if s.endswith("."):
            s = s[:-1]
    if s.startswith("-") and float(s.replace("e", "E")) == 0:
        s = s[1:]
    return s + ((" " + unit) if unit else "")


def count(n):
    return "{:,}".format(int(n))


def dev(x, ref):
    if x is None:
        return "-"
    return "%+.1f %%" % (100.0 * (float(x) / float(ref) - 1.0))


def sci(x):
    """4 significant digits in powers of ten: 2.583e5."""
    m, e = ("%.3e" % float(x)).split("e")
    return "%se%d" % (m, int(e))


def mm(x):
    """A length as given (data, options): 30 mm."""
    return "%g mm" % float(x)


def cmd(args):
    return "`sccmix simulate %s --json`" % args


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


blocks = {}

# --- coarse CI runs ------------------------------------------------------------------------
cs, cj, cl = load("coarse_slump"), load("coarse_jring"), load("coarse_lbox")
rows = [
    [cmd("slump mix4 --particles 3000 --until 1.0"), count(cs["particles"]), sig(cs["spacing_mm"], "mm"),
     count(cs["steps"]), "spread %s" % sig(cs["spread_mm"], "mm"),
     "max volume error %s" % sig(cs["max_volume_error_pct"], "%"),
     sig(cs["timing"]["pressure_iterations_per_step"]), sig(cs["timing"]["viscosity_iterations_per_step"])],
    [cmd("jring mix4 --particles 3000 --until 0.8"), count(cj["particles"]), sig(cj["spacing_mm"], "mm"),
     count(cj["steps"]), "SF_J %s, P_J %s" % (sig(cj["spread_mm"], "mm"), sig(cj["blocking_step_mm"], "mm")),
     "max volume error %s" % sig(cj["max_volume_error_pct"], "%"),
     sig(cj["timing"]["pressure_iterations_per_step"]), sig(cj["timing"]["viscosity_iterations_per_step"])],
    [cmd("lbox mix4 --particles 4000 --until 0.8"), count(cl["particles"]), sig(cl["spacing_mm"], "mm"),
     count(cl["steps"]), "t200 %s, t400 %s, front %s" % (sig(cl["t200_s"], "s"), sig(cl["t400_s"], "s"),
                                                       sig(cl["front_mm"], "mm")),
     "H1 %s, H2 %s, behind the bars %s" % (sig(cl["h1_mm"], "mm"), sig(cl["h2_mm"], "mm"),
                                           sig(cl["behind_bars_pct"], "%")),
     sig(cl["timing"]["pressure_iterations_per_step"]), sig(cl["timing"]["viscosity_iterations_per_step"])],
]
blocks["coarse"] = table(["command", "particles", "spacing", "steps", "flow", "check",
                          "PPE it/step", "viscous it/step"], rows)

if level == "full":
    # --- analytic checks -------------------------------------------------------------------
    text = open(os.path.join(work, "analytic.txt")).read()

    def status(*tests):
        res = []
        for t in tests:
            if re.search(r"\[       OK \] %s\b" % re.escape(t), text):
                res.append("pass")
            elif re.search(r"\[  FAILED  \] %s\b" % re.escape(t), text):
                res.append("**FAIL**")
            else:
                res.append("not run")
        return "pass" if all(r == "pass" for r in res) else ", ".join(res)

    def grab(pattern):
        m = re.search(pattern, text)
        return m.groups() if m else None

    rows = []
    g = grab(r"hydrostatic: mean error ([\d.]+) %, max ([\d.]+) %")
    rows.append(["`Hydrostatic.PressureMatchesRhoGDepth`: column 0.2 m at rest, 0.5 s",
                 "p = rho g depth", "mean < 5 %, max < 10 % of rho g H",
                 "mean %s %%, max %s %%" % g if g else "-",
                 status("Hydrostatic.PressureMatchesRhoGDepth")])
    pois = {}
    for m in re.finditer(r"poiseuille eta_max (\S+): y ([-+\d.]+)\s+u \S+\s+analytic \S+\s+\(([\d.]+) %\)", text):
        cap, y, e = m.group(1), float(m.group(2)), float(m.group(3))
        d = pois.setdefault(cap, [0.0, 0.0])
        d[0] = max(d[0], e)
        if abs(y) < 5.0 / 1500.0:
            d[1] = max(d[1], e)
    if pois:
        res = "; ".join("eta_max %s Pa s: profile %.2f %%, plug %.2f %%" % (k.replace("e+0", "e"), v[0], v[1])
                        for k, v in sorted(pois.items(), key=lambda kv: float(kv[0])))
    else:
        res = "-"
    rows.append(["`Poiseuille.*`: Bingham channel flow (tau_y 5 Pa, plug half-width 3.3 mm), 0.8 s",
                 "analytic Bingham profile with its plug", "each layer < 5 % of u_max, with eta_max 1e3, 1e4, 1e5 Pa s",
                 res, status("Poiseuille.BinghamProfileWithPlug", "Poiseuille.ConvergedInViscosityCap")])
    g = grab(r"taylor-green: decay rate ([\d.]+) /s \(12 per wavelength\), ([\d.]+) /s \(24\), analytic ([\d.]+) /s: "
             r"errors ([\d.]+) %, ([\d.]+) %")
    rows.append(["`TaylorGreen.ViscousDecayConvergesToAnalytic`: periodic 3D vortex, Re 1.6",
                 "energy decay rate 3 nu k^2 = %s /s" % (g[2] if g else "-"),
                 "24 per wavelength < 5 %, below 0.7 x the 12's; max speed never rises",
                 ("12 per wavelength %s /s (-%s %%), 24: %s /s (-%s %%)" % (g[0], g[3], g[1], g[4])
                  if float(g[0]) < float(g[2]) else
                  "12 per wavelength %s /s (error %s %%), 24: %s /s (error %s %%)" % (g[0], g[3], g[1], g[4]))
                 if g else "-", status("TaylorGreen.ViscousDecayConvergesToAnalytic")])
    g = grab(r"dam break: mean error ([\d.]+) %, max ([\d.]+) %")
    v = grab(r"dam break: largest volume drift ([\d.]+) %")
    rows.append(["`DamBreak.*`: water column a x 2a, a/16, quasi-2D",
                 "front against Martin & Moyce (1952), 8 points; geometric volume to T = 3",
                 "front: mean < 10 %, each < 20 %; volume drift < 1 %",
                 ("front mean %s %%, max %s %%" % g if g else "-")
                 + ("; largest volume drift %s %%" % v[0] if v else ""),
                 status("DamBreak.FrontFollowsMartinMoyce", "DamBreak.VolumeDriftUnderOnePercent")])
    ea = eb = ev = 0.0
    seen = False
    for m in re.finditer(r"drop \(12 per radius\): A0 t ([\d.]+)\s+a ([-+\d.]+) %\s+b ([-+\d.]+) %\s+area ([-+\d.]+) %", text):
        seen = True
        ea, eb, ev = max(ea, abs(float(m.group(2)))), max(eb, abs(float(m.group(3)))), max(ev, abs(float(m.group(4))))
    rows.append(["`EllipticalDrop.FollowsAnalyticSemiAxesAndKeepsItsArea`: Monaghan's (1994) drop, 12 per radius, to A0 t = 0.5",
                 "semi-axes from the analytic ODE; area a b", "a, b, area each within 1 %",
                 "largest errors: a %.2f %%, b %.2f %%, area %.2f %%" % (ea, eb, ev) if seen else "-",
                 status("EllipticalDrop.FollowsAnalyticSemiAxesAndKeepsItsArea")])
    g = grab(r"spread: stopped (\d) at ([-\d.]+) s, final ([\d.]+) mm, Roussel-Coussot ([\d.]+) mm")
    rows.append(["`Spread.RousselCoussotFinalSpread`: cone of a viscous Bingham fluid (200 Pa, 50 Pa s), no-slip plate, 5,000 particles",
                 "final spread of Roussel & Coussot (2005): %s mm" % (g[3] if g else "-"), "within 10 %",
                 ("%s mm (%s), stopped at %s s" % (g[2], dev(float(g[2]), float(g[3])), g[1]))
                 if g else "-", status("Spread.RousselCoussotFinalSpread")])
    film = {}
    for m in re.finditer(r"(friction|no-slip)( \(at the surface\))? film of (\d+) layers .*?\(analytic \S+, ([-+\d.]+) %\)", text):
        film[(m.group(1), bool(m.group(2)), int(m.group(3)))] = float(m.group(4))
    def fl(kind, surf, n):
        x = film.get((kind, surf, n))
        return "-" if x is None else "%+.1f %%" % x
    rows.append(["`FallingFilm.*`: 16 mm film of Mix 4 on a vertical wall, SCC numerics, 0.3 s",
                 "flux of the steady Bingham film with the wall's slip (Nusselt)",
                 "8 layers < 15 %, 16 layers < 7 % and < 0.6 x the 8's; read at the surface: 16 layers < 5 %",
                 "friction wall %s / %s, no-slip wall %s / %s, friction read at the surface %s / %s (8 / 16 layers)"
                 % (fl("friction", False, 8), fl("friction", False, 16), fl("no-slip", False, 8),
                    fl("no-slip", False, 16), fl("friction", True, 8), fl("friction", True, 16)),
                 status("FallingFilm.DrainsAtTheAnalyticRateToFirstOrderInTheSpacing",
                        "FallingFilm.FrictionReadAtTheWallSurfaceRemovesTheHalfSpacingLag")])
    blocks["analytic"] = table(["test and case", "compared with", "tolerance", "result", "status"], rows)

    # --- Mix 4 calibration -------------------------------------------------------------------
    s = load("slump")
    l28, l30, l32 = load("slump_layer28"), load("slump_23581"), load("slump_layer32")
    rows = [[cmd("slump mix4"), mm(s["wall_friction_layer_mm"]), sig(s["t500_s"], "s"), dev(s["t500_s"], 2.2),
             "%s at %s s%s" % (sig(s["spread_mm"], "mm"), sig(s["simulated_time_s"]),
                               " (stopped)" if s["stopped"] else ", still spreading"),
             dev(s["final_spread_mm"] if s["stopped"] else s["spread_mm"], 805.0),
             sig(s["cone_residue_pct"], "%"), sig(s["max_volume_error_pct"], "%"), count(s["steps"])]]
    for r, a in ((l28, "slump mix4 --until 2.6 --friction-layer-mm 28"), (l30, "slump mix4 --particles 23581 --until 2.6"),
                 (l32, "slump mix4 --until 2.6 --friction-layer-mm 32")):
        rows.append([cmd(a), mm(r["wall_friction_layer_mm"]), sig(r["t500_s"], "s"), dev(r["t500_s"], 2.2),
                     "%s at %s s" % (sig(r["spread_mm"], "mm"), sig(r["simulated_time_s"])), "",
                     sig(r["cone_residue_pct"], "%"), sig(r["max_volume_error_pct"], "%"), count(r["steps"])])
    blocks["slump-calibration"] = table(["command", "plate friction layer", "t500", "vs lab 2.2 s", "spread",
                                         "vs lab 805 mm", "left with the cone", "max volume error", "steps"], rows)

    # --- resolution ----------------------------------------------------------------------------
    rows = []
    for n in (11790, 23581, 47162):
        r = load("slump_%d" % n)
        rows.append([cmd("slump mix4 --particles %d --until 2.6" % n), count(r["particles"]), sig(r["spacing_mm"], "mm"),
                     sig(r["t500_s"], "s"), dev(r["t500_s"], 2.2), sig(r["spread_mm"], "mm"),
                     sig(r["cone_residue_pct"], "%"), sig(r["max_volume_error_pct"], "%"), count(r["steps"])])
    blocks["resolution-slump"] = table(["command", "particles", "spacing", "t500", "vs lab 2.2 s", "spread at 2.6 s",
                                        "left with the cone", "max volume error", "steps"], rows)
    rows = []
    for a, r in (("lbox mix4 --bars 3 --particles 29784", load("lbox_29784")), ("lbox mix4 --bars 3", load("lbox"))):
        rows.append([cmd(a), count(r["particles"]), sig(r["spacing_mm"], "mm"), sig(r["t200_s"], "s"), sig(r["t400_s"], "s"),
                     sig(r["level_off_s"], "s"), "%s / %s mm" % (sig(r["h1_mm"]), sig(r["h2_mm"])),
                     sig(r["passing_ratio"]), sig(r["behind_bars_pct"], "%"), count(r["steps"])])
    blocks["resolution-lbox"] = table(["command", "particles", "spacing", "t200", "t400", "level-off", "H1 / H2",
                                       "PL", "behind the bars", "steps"], rows)

    # --- L-box and J-ring at the default resolution ------------------------------------------
    lb, jr = load("lbox"), load("jring")
    rows = []
    for key, name, thesis, lab in (("t200_s", "t200", "0.30", "0.35"), ("t400_s", "t400", "0.64", "0.76"),
                                   ("level_off_s", "level-off", "6.0", "7.23")):
        rows.append([name, sig(lb[key], "s"), "%s s" % thesis, dev(lb[key], thesis), "%s s" % lab, dev(lb[key], lab)])
    rows.append(["H1 / H2", "%s / %s mm" % (sig(lb["h1_mm"]), sig(lb["h2_mm"])), "", "", "", ""])
    rows.append(["PL = H2/H1", "%s (%s)" % (sig(lb["passing_ratio"]), lb["pl_class"] or "no class"), "", "",
                 "EN 206 PL2: >= 0.80 with 3 bars", ""])
    rows.append(["behind the bars", sig(lb["behind_bars_pct"], "% of the sample"), "", "", "", ""])
    blocks["lbox"] = ("%s, %s particles at %s, %s steps, %s s of flow:\n\n" %
                      (cmd("lbox mix4 --bars 3"), count(lb["particles"]), sig(lb["spacing_mm"], "mm"),
                       count(lb["steps"]), sig(lb["simulated_time_s"]))
                      + table(["", "sccmix", "thesis 3D", "vs thesis", "lab", "vs lab"], rows))
    rows = [
        ["SF_J (spread at the end, %s s)" % sig(jr["simulated_time_s"]), sig(jr["spread_mm"], "mm"),
         "SF %s" % sig(jr["slump_spread_mm"], "mm")],
        ["t500J", sig(jr["t500j_s"], "s"), "t500 %s" % sig(s["t500_s"], "s")],
        ["centre height, outside heights (+x, -x, +y, -y)",
         "%s mm; %s mm" % (sig(jr["centre_height_mm"]), " / ".join(sig(h) for h in jr["outside_heights_mm"])), ""],
        ["blocking step P_J [2.3]", "%s (%s)" % (sig(jr["blocking_step_mm"], "mm"), jr["pj_class"] or "no class"), ""],
        ["SF - SF_J", sig(jr["sf_minus_sfj_mm"], "mm"), jr["blocking_rating"] or "-"],
        ["max volume error", sig(jr["max_volume_error_pct"], "%"), sig(s["max_volume_error_pct"], "%")],
    ]
    blocks["jring"] = ("%s after %s in the same database, %s particles, %s bars of %s:\n\n" %
                       (cmd("jring mix4"), cmd("slump mix4"), count(jr["particles"]), jr["bars"],
                        mm(jr["bar_diameter_mm"]))
                       + table(["", "J-ring", "slump (same recipe)"], rows))

    # --- speed ---------------------------------------------------------------------------------
    cpu = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    def cpu_use(name):
        """CPU time / wall time of a run (bash's time): the cores it kept busy on average."""
        try:
            real, user, system = (float(x) for x in open(os.path.join(work, name + ".time")).read().split()[:3])
            return "%.2f" % ((user + system) / real)
        except (OSError, ValueError):
            return "-"

    rows = []
    for a, r, name in (("slump mix4", s, "slump"), ("jring mix4", jr, "jring"), ("lbox mix4 --bars 3", lb, "lbox")):
        t = r["timing"]
        rows.append([cmd(a), count(r["particles"]), sig(r["simulated_time_s"], "s"), count(r["steps"]),
                     "%.0f s" % r["wall_time_s"], "%.0f ms" % (1e3 * r["wall_time_s"] / r["steps"]), cpu_use(name),
                     sci(t["particle_steps_per_s"]), sig(t["pressure_iterations_per_step"]),
                     sig(t["viscosity_iterations_per_step"]),
                     "%.0f / %.0f / %.0f / %.0f / %.0f %%" % tuple(100 * t[k] / t["total_s"] for k in
                         ("neighbour_search_s", "corrections_rheology_s", "viscosity_s", "pressure_s", "rest_s"))])
    blocks["speed"] = ("Machine: %d cores (%s), %s OpenMP threads; `scripts/validate.sh --full` took %d min.\n\n"
                       % (os.cpu_count() or 0, cpu, threads, round(total / 60))
                       + table(["command", "particles", "flow", "steps", "wall time", "per step",
                                "CPU time / wall time", "particle-steps/s",
                                "PPE it/step", "viscous it/step",
                                "neighbours / corrections + rheology / viscosity / pressure / rest"], rows))

if level == "heterogeneous":
    def seg_row(args, r):
        g = r["segregation"]
        fr = " / ".join("%s %s" % (x["name"], sig(100 * x["aggregate_fraction"], "%")) for x in g["regions"])
        return [cmd(args), count(r["particles"]), sig(r["plastic_viscosity_pa_s"], "Pa s"),
                sig(r.get("t500_s") if "t500_s" in r else r.get("t200_s"), "s"), fr,
                "%s (%s)" % (sig(g["index"], "%"), "pass" if g["pass"] else "fail"), count(r["steps"]),
                "%.0f s" % r["wall_time_s"]]
    rows = [seg_row("slump mix4 --aggregates --until 4", load("het_slump_mix4")),
            seg_row("slump mix4 --aggregates --until 4 --seed 2", load("het_slump_mix4_seed2")),
            seg_row("slump mix4 --aggregates --until 4 --particles 11790", load("het_slump_mix4_half")),
            seg_row("slump mix4 --aggregates --until 4 --particles 47162", load("het_slump_mix4_double")),
            seg_row("jring mix4 --aggregates --until 4", load("het_jring_mix4")),
            seg_row("lbox mix4 --bars 3 --aggregates", load("het_lbox_mix4")),
            seg_row("slump mix6 --aggregates --until 4", load("het_slump_mix6"))]
    a4 = load("het_slump_mix4")["aggregates"]
    blocks["aggregates"] = ("Mix 4's carrier: %s kg/m3, %s (the mix: %s); classes %s.\n\n" %
                            (sig(a4["carrier_density_kg_m3"]), sig(a4["carrier_plastic_viscosity_pa_s"], "Pa s"),
                             sig(a4["mix_plastic_viscosity_pa_s"], "Pa s"),
                             ", ".join("%s %s of the volume, %s particles" % (c["name"], sig(c["volume_fraction"]),
                                                                            count(c["particles"])) for c in a4["classes"]))
                            + table(["command", "particles", "carrier viscosity", "t500 (L-box: t200)",
                                     "aggregate share by region", "segregation index", "steps", "wall time"], rows))
    rows = []
    for args, name in (("slump mix4 --aggregates --until 4", "het_slump_mix4"),
                       ("slump mix6 --aggregates --until 4", "het_slump_mix6")):
        for p in load(name)["segregation"]["planes"]:
            a, c = p["aggregate_weibull"], p["carrier_weibull"]
            rows.append([cmd(args), p["name"], count(a["n"]),
                         "%s +- %s, %s +- %s mm" % (sig(a["shape_k"]), sig(a["shape_se"]), sig(a["scale_mm"]), sig(a["scale_se_mm"])),
                         count(c["n"]),
                         "%s +- %s, %s +- %s mm" % (sig(c["shape_k"]), sig(c["shape_se"]), sig(c["scale_mm"]), sig(c["scale_se_mm"]))])
    blocks["aggregates-planes"] = table(["command", "plane", "aggregate particles", "Weibull k, scale",
                                         "carrier particles", "Weibull k, scale"], rows)

    def fib_row(args, r):
        f = r["fibres"]
        first = f["over_time"][0]
        sec = f["section"]
        return [cmd(args), count(r["particles"]), count(f["count"]),
                "%s -> %s deg" % (sig(first["mean_theta_deg"]), sig(f["mean_theta_deg"])),
                "%s -> %s" % (sig(first["orientation_tensor"][2][2]), sig(f["orientation_tensor"][2][2])),
                "%s -> %s (%s)" % (sig(first["orientation_factor"]), sig(f["orientation_factor"]), sec["plane_mm"]),
                "%s: %s circles, %s ellipses, %s rectangles; r/a %s; S-L %s" % (
                    count(sec["cut"]), sec["circles"], sec["ellipses"], sec["rectangles"],
                    sig(sec["orientation_factor"]), sig(sec["soroushian_lee_factor"])),
                "%s / %s" % (sig(f["constraint"]["passes_per_step"]), "%.1e" % f["constraint"]["max_length_error"]),
                "%s of %.0f s" % (sig(r["timing"]["phases_s"]["fibre constraints"], "s"), r["wall_time_s"])]
    rows = [fib_row("slump mix8 --until 4", load("het_slump_mix8")),
            fib_row("slump mix8 --particles 11790 --until 4", load("het_slump_mix8_half")),
            fib_row("slump mix6 --aggregates --until 4", load("het_slump_mix6")),
            fib_row("lbox mix8 --bars 2 --until 8", load("het_lbox_mix8"))]
    s0 = load("het_section0")
    # the Buffon count of an isotropic suspension, n_v A L0 / 2, in the Abrams cone (EN 12350-8:
    # 100 / 200 mm, 300 mm high) cut through its axis
    cone_m3 = math.pi * 0.3 / 3 * (0.05 ** 2 + 0.05 * 0.1 + 0.1 ** 2)
    section_m2 = 0.5 * (0.1 + 0.2) * 0.3
    buffon = s0["fibres"] / cone_m3 * section_m2 * 0.030 / 2
    blocks["fibres"] = (table(["command", "particles", "fibres", "mean theta, 0 -> end", "A_zz, 0 -> end",
                               "orientation factor, 0 -> end (plane)", "section at the end",
                               "constraint passes per step / max |L - L0| / L0", "constraint time"], rows)
                        + "\n\nThe cone's diametrical section at time 0, `sccmix fibres section RUN --plane y=0 --time 0` "
                          "on the Mix 8 slump run: %s of %s fibres cut (%s circles, %s ellipses, %s rectangles), "
                          "section orientation factor %s; an isotropic suspension in the cone: %s fibres cut "
                          "(n_v A L0 / 2, A = 45,000 mm2; Poisson sd %s), section orientation factor 2/3."
                          % (count(s0["cut"]), count(s0["fibres"]), s0["circles"], s0["ellipses"],
                             s0["rectangles"], sig(s0["orientation_factor"]), sig(buffon),
                             sig(math.sqrt(buffon))))

if level == "tables":
    def scmd(args):
        return "`sccmix %s --json`" % args

    e, th = load("engine_mix4"), load("thesis_mix4")
    cols = (("t500_s", "t500_s"), ("lbox_t200_s", "lbox_t200_s"), ("lbox_t400_s", "lbox_t400_s"),
            ("lbox_level_off_s", "lbox_level_off_s"))
    rows = []
    for i, eta in enumerate(e["plastic_viscosity_pa_s"]):
        row = [sig(eta, "Pa s")]
        j = th["plastic_viscosity_pa_s"].index(eta) if eta in th["plastic_viscosity_pa_s"] else None
        for ce, ct in cols:
            x = e[ce][i]
            ref = th[ct][j] if j is not None else None
            row.append("%s / %s (%s)" % (sig(x), sig(ref), dev(x, ref) if ref else "-"))
        rows.append(row)
    walls = [r["wall_time_s"] for r in e["provenance"]["runs"]]
    scenes = [r["scene"] for r in e["provenance"]["runs"]]
    wall = lambda sc: sum(w for w, s_ in zip(walls, scenes) if s_ == sc)
    blocks["tables-thesis"] = (
        "engine_mix4 (%s kg/m3, %s Pa; engine %s) against thesis_mix4 (the thesis's Tables 7.1/7.2, "
        "%s kg/m3, %s Pa; its L-box in 2D), engine / thesis (engine - thesis). The runs' wall times: "
        "slump %.0f s, L-box %.0f s (%d runs).\n\n" % (
            sig(e["density_kg_m3"]), sig(e["yield_stress_pa"]), e["provenance"]["engine_version"],
            sig(th["density_kg_m3"]), sig(th["yield_stress_pa"]), wall("slump"), wall("lbox"), len(walls))
        + table(["plastic viscosity", "t500 (s)", "L-box t200 (s)", "L-box t400 (s)", "level-off (s)"], rows))

    rows = []
    for args, name in (("tables fit thesis_mix4 --model all", "fit_thesis"),
                       ("tables fit engine_mix4 --model all", "fit_mix4"),
                       ("tables fit engine_grid", "fit_grid"),
                       ("tables fit engine_mix4 engine_grid", "fit_both")):
        f = load(name)
        for m in f["models"]:
            cells = []
            for out in ("t500_s", "t200_s", "t400_s", "level_off_s"):
                o = m["outputs"].get(out)
                cells.append("%s / %s (%d)" % (sig(o["loo"]["rms_pct"]), sig(o["loo"]["max_abs_pct"]), o["loo"]["rows"])
                             if o and o.get("fitted") else "-")
            rows.append([scmd(args), m["model"]] + cells)
    blocks["tables-loo"] = table(["command", "model", "t500", "t200", "t400", "level-off"], rows)

    rows = []
    runs = [("design --grade %s --count 1 --verify" % g, "verify_%s" % g) for g in (35, 45, 60, 80, 100)]
    runs.append(("design --grade 80 --t500 2.5 --verify", "verify_t500"))
    inside = inside2 = total_rows = 0
    worst = 0.0
    for args, name in runs:
        d = load(name)
        for m, v in zip(d["mixes"], d["verification"]):
            t = v["t500_s"]
            p = m["predicted"]
            total_rows += 1
            inside += 1 if t["within_one_sd"] else 0
            worst = max(worst, abs(t["difference_s"]) / t["predicted_sd_s"])
            inside2 += 1 if abs(t["difference_s"]) <= 2 * t["predicted_sd_s"] else 0
            rows.append([scmd(args), v["mix"], sig(p["plastic_viscosity_pa_s"], "Pa s"), sig(p["density_kg_m3"], "kg/m3"),
                         "%s +- %s" % (sig(t["predicted_s"]), sig(t["predicted_sd_s"])), sig(t["simulated_s"]),
                         sig(t["difference_s"]), "%.2f" % (abs(t["difference_s"]) / t["predicted_sd_s"]),
                         sig(t["within_one_sd"]), sig("t500_s" in (p.get("extrapolated_outputs") or []))])
    blocks["tables-verify"] = (table(["command", "mix", "plastic viscosity", "density", "predicted t500 (s)",
                                      "simulated t500 (s)", "difference (s)", "|difference| / sd", "within one sd",
                                      "t500 extrapolated"], rows)
                               + "\n\n%d of %d simulated t500 lie within one sd of the prediction and %d within two"
                               " sd (of a calibrated sd about 68 %% and 95 %%), all within %.2f sd."
                               % (inside, total_rows, inside2, worst))

# --- write ------------------------------------------------------------------------------------
doc = open(target).read()
for name, body in blocks.items():
    pat = re.compile(r"(<!-- validate:%s -->\n)(.*?)(<!-- /validate -->)" % re.escape(name), re.S)
    if not pat.search(doc):
        sys.exit("validate.sh: no marker <!-- validate:%s --> in %s" % (name, target))
    doc = pat.sub(lambda m: m.group(1) + body + "\n" + m.group(3), doc, count=1)
with open(target, "w") as f:
    f.write(doc)
PY

if [ "$check" = 1 ]; then
  if ! diff -u "$DOC" "$target"; then
    echo "validate: docs/validation.md differs from the code's figures (above); run scripts/validate.sh --$level" >&2
    exit 1
  fi
  echo "validate: docs/validation.md matches ($level, ${total} s)" >&2
else
  echo "validate: docs/validation.md rewritten ($level, ${total} s)" >&2
fi
}

main "$@"; exit $?

#!/usr/bin/env bash
# Times magsph and LAMMPS (SPH package) on the same workload, one after the other, and prints
# both throughputs and their ratio. Not part of CI: it fetches Debian's LAMMPS source package
# (the only download, into the work folder) and builds it once (~10 min on 2 cores).
#
#   scripts/compare_lammps.sh [--particles N] [--threads T] [--steps S] [--rounds R]
#                             [--workdir DIR]
#
# The workload is that of `magsph bench`: a periodic cube of N fluid particles on a simple
# cubic lattice, dx = 0.3, cut-off 0.9, rho0 = 1, c = 1, eta = 0.5, velocities N(0, 0.01), the
# same time step and skin (0.15 dx). LAMMPS runs T MPI ranks (its SPH styles have no OpenMP
# variant); magsph runs T OpenMP threads, bound to cores as the ranks are (OMP_PROC_BIND=true
# unless set). Two variants of each are timed, like for like:
#   continuity  density by the continuity equation, one pair pass a step: LAMMPS's pair
#               sph/taitwater/morris alone, `magsph bench --continuity` (fluid.density =
#               "continuity");
#   summed      density summed every step, two pair passes: LAMMPS's hybrid/overlay
#               sph/rhosum 1 + sph/taitwater/morris, `magsph bench` (the paper's model).
# Each of the R rounds (default 1) times magsph and LAMMPS on one variant back to back, then on
# the other, so that the two runs of a ratio are as close in time as they can be (the shared
# machine changes speed from one minute to the next); with R > 1 the median ratio follows.
# docs/PERFORMANCE.md says where the workloads differ (kernel, EOS, list halves).
set -euo pipefail

particles=100000 threads=2 steps=50 rounds=1
root="$(cd "$(dirname "$0")/.." && pwd)"
workdir="$root/build/lammps-compare"
while [ $# -gt 0 ]; do
  case "$1" in
    --particles) particles="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    --workdir) workdir="$2"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "compare_lammps: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done

case "$rounds" in ''|*[!0-9]*|0) echo "compare_lammps: --rounds takes a positive integer" >&2; exit 2 ;; esac

"$root/scripts/install-deps.sh" --compare
mkdir -p "$workdir"

# magsph, release build.
magsph="$root/build/release/app/magsph"
if [ ! -x "$magsph" ]; then
  (cd "$root" && cmake --preset release >/dev/null && cmake --build --preset release --target magsph)
fi

# LAMMPS from Debian's source package, SPH package only, MPI, the same compiler flags.
lmp="$workdir/lammps-build/lmp_mpi"
if [ ! -x "$lmp" ]; then
  apt_dir="$workdir/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/sources" "$workdir/src"
  cat >"$apt_dir/sources/debian-src.sources" <<'EOF'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
EOF
  apt_opts=(-o "Dir::Etc::SourceList=/dev/null" -o "Dir::Etc::SourceParts=$apt_dir/sources"
            -o "Dir::State::Lists=$apt_dir/lists" -o "Debug::NoLocking=1")
  apt-get "${apt_opts[@]}" update -qq
  (cd "$workdir/src" && apt-get "${apt_opts[@]}" source --download-only -qq lammps)
  tarball="$(ls "$workdir"/src/lammps_*.orig.tar.xz | head -n1)"
  tar -xJf "$tarball" -C "$workdir/src"
  src_dir="$(ls -d "$workdir"/src/lammps-*/ | head -n1)"
  cmake -S "$src_dir/cmake" -B "$workdir/lammps-build" -G Ninja -D CMAKE_BUILD_TYPE=Release \
    -D BUILD_MPI=on -D BUILD_OMP=off -D PKG_SPH=on -D LAMMPS_MACHINE=mpi \
    -D CMAKE_CXX_FLAGS="-O3 -march=native" >/dev/null
  cmake --build "$workdir/lammps-build"
fi

export OMP_PROC_BIND="${OMP_PROC_BIND:-true}"
json="$workdir/magsph_bench.json"
run_magsph() { # [--continuity]; sets side, dt, skin and rate (particle-steps/s) from its JSON
  "$magsph" bench --particles "$particles" --threads "$threads" --steps "$steps" "$@" \
    --json "$json" >&2
  read -r side dt skin rate < <(/usr/bin/python3 -c \
    'import json,sys; j=json.load(open(sys.argv[1])); print(j["side"], j["dt"], j["skin"], j["particle_steps_per_second"])' \
    "$json")
}
deck="$workdir/in.sph_bench"
cat >"$deck" <<'EOF'
# The magsph bench workload: periodic cube on a simple cubic lattice of spacing 0.3.
units          si
dimension      3
boundary       p p p
atom_style     sph
lattice        sc 0.3
region         box block 0 ${n} 0 ${n} 0 ${n}
create_box     1 box
create_atoms   1 box
mass           1 0.027
set            type 1 sph/rho 1.0
variable       ux atom normal(0.0,0.01,1234)
variable       uy atom normal(0.0,0.01,5678)
variable       uz atom normal(0.0,0.01,9012)
velocity       all set v_ux v_uy v_uz
include        ${pairs}
neighbor       ${skin} bin
neigh_modify   every 1 delay 0 check yes
fix            1 all sph
timestep       ${dt}
thermo         100000
run            3
run            ${steps}
EOF
cat >"$workdir/pairs_continuity.in" <<'EOF'
pair_style     sph/taitwater/morris
pair_coeff     1 1 1.0 1.0 0.5 0.9
EOF
cat >"$workdir/pairs_summed.in" <<'EOF'
pair_style     hybrid/overlay sph/rhosum 1 sph/taitwater/morris
pair_coeff     1 1 sph/rhosum 0.9
pair_coeff     1 1 sph/taitwater/morris 1.0 1.0 0.5 0.9
EOF

mpi=(mpirun -np "$threads" --bind-to core)
[ "$(id -u)" -ne 0 ] || mpi+=(--allow-run-as-root)
run_lammps() { # variant -> particle-steps/s
  local log="$workdir/log_$1.lammps"
  "${mpi[@]}" "$lmp" -in "$deck" -var n "$side" -var steps "$steps" -var dt "$dt" \
    -var skin "$skin" -var pairs "$workdir/pairs_$1.in" -log "$log" -screen none
  # The last "Loop time of T on P procs for S steps with N atoms" is the timed run.
  grep "Loop time of" "$log" | tail -n1 | awk '{print $9 * $12 / $4}'
}
results=()
for ((r = 1; r <= rounds; ++r)); do
  # magsph first: its JSON gives LAMMPS's lattice side, time step and skin.
  run_magsph; ours="$rate"
  summed="$(run_lammps summed)"
  run_magsph --continuity; ours_continuity="$rate"
  continuity="$(run_lammps continuity)"
  results+=("$ours" "$summed" "$ours_continuity" "$continuity")
done

/usr/bin/python3 - "$threads" "$steps" "$side" "${results[@]}" <<'EOF'
import statistics, sys
t, s, side = sys.argv[1], sys.argv[2], int(sys.argv[3])
v = list(map(float, sys.argv[4:]))
rounds = [v[k:k + 4] for k in range(0, len(v), 4)]
print(f"\nSame workload: {side**3} particles ({side}^3), {t} threads/ranks, {s} steps")
for k, (ours, summed, ours_cont, cont) in enumerate(rounds, 1):
    if len(rounds) > 1:
        print(f" round {k}:")
    print("  summed density, two pair passes a step:")
    print(f"    magsph bench                                 {ours:10.4g} particle-steps/s")
    print(f"    LAMMPS sph/rhosum + sph/taitwater/morris     {summed:10.4g} particle-steps/s"
          f"   magsph / LAMMPS = {ours / summed:.2f}")
    print("  density by continuity, one pair pass a step:")
    print(f"    magsph bench --continuity                    {ours_cont:10.4g} particle-steps/s")
    print(f"    LAMMPS sph/taitwater/morris                  {cont:10.4g} particle-steps/s"
          f"   magsph / LAMMPS = {ours_cont / cont:.2f}")
if len(rounds) > 1:
    med = lambda i, j: statistics.median(r[i] / r[j] for r in rounds)
    print(f" median over {len(rounds)} rounds: summed {med(0, 1):.2f}, continuity {med(2, 3):.2f}")
EOF

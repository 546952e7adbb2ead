#!/usr/bin/env bash
# Builds the Debian package of the current tree and tries it as a user of the package would:
# run by hand, as root, on Debian 12 (it installs and removes packages).
#
#   scripts/check-deb.sh [--keep] [--fresh]
#
#  1. installs the build dependencies that are missing (scripts/install-deps.sh, and file, which
#     CPack's dpkg-shlibdeps step needs);
#  2. configures ./build-deb with the prefix /usr (no tests, benchmarks or demos), builds it and
#     runs `cpack -G DEB` there;
#  3. apt-get installs build-deb/csc3d_<version>_<arch>.deb;
#  4. from a temporary directory outside the tree: builds tests/ompl/package_consumer (with
#     find_package(csc3d), no CMAKE_PREFIX_PATH) and runs its two programs, configures and
#     builds a project that asks for every component, runs `csc3d solve` from PATH, and solves a
#     path with `/usr/bin/python3 -c "import csc3d; ..."`;
#  5. checks that `dpkg -L csc3d` lists the headers, libraries, CMake package, program and
#     module, and that every Debian package whose files those builds and programs used is
#     reached from csc3d's Depends (or is part of the toolchain: build-essential, cmake);
#  6. removes the package again (apt-get remove), unless --keep.
#
# --fresh: steps 3 to 5 run in a fresh Debian 12 root instead of on this machine, which has
# every dependency installed already, so that a package missing from Depends shows. The root is
# `debootstrap --variant=minbase bookworm` from the Debian mirror of /etc/apt/sources.list(.d),
# made once and kept as a tarball in $CSC3D_CHROOT_CACHE (default /var/cache/csc3d-check-deb;
# outside the tree). Each run unpacks it anew, writes this machine's bookworm, bookworm-updates
# and bookworm-security entries into its sources.list, mounts /proc and /dev (unmounted on exit),
# and in it, by chroot: apt-get update, apt-get install --no-install-recommends the package,
# build-essential and cmake (nothing else), then steps 4 and 5. The root is deleted afterwards,
# unless --keep. The downloaded .debs are kept in $CSC3D_CHROOT_CACHE/apt-archives for the
# next run. (--in-root is how the script runs itself inside the root.)
#
# Exits non-zero with a message naming the failed step. Environment: JOBS (build parallelism,
# default nproc), CSC3D_CHROOT_CACHE.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(pwd)
keep=0
mode=host
for arg in "$@"; do
  case "$arg" in
    --keep) keep=1 ;;
    --fresh) mode=fresh ;;
    --in-root) mode=in-root ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "check-deb: unknown argument '$arg' (use --keep, --fresh or --help)" >&2; exit 2 ;;
  esac
done

step="start"
# The file --fresh puts in the root it makes.
marker=/etc/csc3d-check-deb-root
fail() {
  echo "check-deb: FAILED at '$step': $*" >&2
  # Inside the fresh root: the step, for the message of the script outside.
  if [ "$mode" = in-root ] && [ -f "$marker" ]; then echo "$step" >"$src/failed-step"; fi
  exit 1
}
say() { step="$1"; echo "check-deb: == $1" >&2; }
[ "$(id -u)" -eq 0 ] || fail "needs root (it installs and removes packages): sudo $0"
command -v apt-get >/dev/null || fail "needs a Debian system (apt-get)"
if [ "$mode" = in-root ] && [ ! -f "$marker" ]; then
  fail "--in-root is for the root that --fresh makes (no $marker here)"
fi
if [ "$mode" = fresh ]; then
  cache=$(realpath -m "${CSC3D_CHROOT_CACHE:-/var/cache/csc3d-check-deb}")
  case "$cache/" in
    "$src"/*) fail "CSC3D_CHROOT_CACHE=$cache is inside the tree: use a directory outside it" ;;
  esac
fi

tmp=$(mktemp -d /tmp/csc3d-check-deb.XXXXXX)
installed=0
# --fresh: the directories to unmount and delete on exit (the root, a debootstrap under way).
roots=()
cleanup() {
  rc=$?
  if [ "$installed" -eq 1 ] && [ "$keep" -eq 0 ]; then
    echo "check-deb: == removing the package (apt-get remove -y csc3d)" >&2
    DEBIAN_FRONTEND=noninteractive apt-get remove -y csc3d >/dev/null || {
      echo "check-deb: FAILED to remove the package csc3d" >&2; rc=1; }
  fi
  for r in ${roots[@]+"${roots[@]}"}; do
    unmount_under "$r" || rc=1
    if [ "$keep" -eq 1 ] && [ "$r" = "${root:-}" ]; then
      echo "check-deb: --keep: the fresh root stays in $r (chroot $r; rm -rf $r deletes it)" >&2
    else
      remove_dir "$r" || rc=1
    fi
  done
  rm -rf "$tmp"
  if [ "$rc" -eq 0 ]; then
    echo "check-deb: all checks passed$([ "$mode" != in-root ] || echo " in the fresh root") in ${SECONDS} s" >&2
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# The mount points at or below the directory $1, deepest first.
mounts_under() {
  awk -v d="$1" '$2 == d || index($2, d "/") == 1 {print $2}' /proc/self/mounts | sort -r
}
unmount_under() {
  local m
  for m in $(mounts_under "$1"); do
    umount "$m" 2>/dev/null || umount -l "$m" || {
      echo "check-deb: FAILED to unmount $m" >&2; return 1; }
  done
}
# Deletes a root, never through a mount (the bind mount of /dev, say) still in it.
remove_dir() {
  if [ -n "$(mounts_under "$1")" ]; then
    echo "check-deb: not deleting $1, it still has mounts: $(mounts_under "$1" | tr '\n' ' ')" >&2
    return 1
  fi
  rm -rf --one-file-system "$1"
}

build_package() {
  say "build dependencies"
  scripts/install-deps.sh || fail "scripts/install-deps.sh"
  if ! command -v file >/dev/null; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends file >/dev/null ||
      fail "apt-get install file"
  fi

  say "build the package in build-deb"
  cmake -S . -B build-deb -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
    -DCSC3D_BUILD_TESTS=OFF -DCSC3D_BUILD_BENCHMARKS=OFF -DCSC3D_BUILD_DEMOS=OFF \
    -DCSC3D_WITH_PYTHON=ON >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log" >&2; fail "cmake configure"; }
  cmake --build build-deb -j"${JOBS:-$(nproc)}" >"$tmp/build.log" 2>&1 ||
    { tail -n 50 "$tmp/build.log" >&2; fail "cmake --build build-deb"; }
  rm -f build-deb/csc3d_*.deb
  (cd build-deb && cpack -G DEB) >"$tmp/cpack.log" 2>&1 || { cat "$tmp/cpack.log" >&2; fail "cpack -G DEB"; }
  debs=(build-deb/csc3d_*.deb)
  [ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || fail "cpack made no single csc3d_*.deb: ${debs[*]}"
  deb=$src/${debs[0]}
  echo "check-deb: $(basename "$deb"), $(du -h "$deb" | cut -f1)" >&2
  dpkg-deb -f "$deb" Depends | sed 's/^/check-deb: Depends: /' >&2
}

# --fresh: makes the root (or unpacks the cached one), copies the package, this script and the
# consumer project into it, and runs the script there with --in-root.
check_in_fresh_root() {
  local codename=bookworm arch mirror tarball entries boot inner t0
  mkdir -p "$cache" || fail "mkdir -p $cache"
  arch=$(dpkg --print-architecture)
  # This machine's Debian entries for the release, "URI suite component" a line (Debian's
  # components only: another repository can have a suite named bookworm too).
  entries=$(apt-get indextargets --format '$(REPO_URI) $(RELEASE) $(COMPONENT)' \
      'Identifier: Packages' 'Target-Of: deb' |
    awk -v c="$codename" '($2 == c || $2 == c "-updates" || $2 == c "-security") &&
                          $3 ~ /^(main|contrib|non-free|non-free-firmware)$/' | sort -u)
  mirror=$(awk -v c="$codename" '$2 == c {print $1; exit}' <<<"$entries")
  [ -n "$mirror" ] || fail "/etc/apt/sources.list(.d) has no '$codename' entry: no mirror to use"

  tarball=$cache/$codename-$arch-minbase.tar
  if [ ! -f "$tarball" ]; then
    say "debootstrap a Debian 12 root from $mirror (kept as $tarball)"
    if ! command -v debootstrap >/dev/null; then
      DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends debootstrap \
        >"$tmp/apt-debootstrap.log" 2>&1 ||
        { cat "$tmp/apt-debootstrap.log" >&2; fail "apt-get install debootstrap"; }
    fi
    t0=$SECONDS
    boot=$(mktemp -d "$cache/debootstrap.XXXXXX")
    roots+=("$boot")
    debootstrap --variant=minbase --arch="$arch" "$codename" "$boot" "$mirror" \
      >"$tmp/debootstrap.log" 2>&1 ||
      { tail -n 30 "$tmp/debootstrap.log" >&2; fail "debootstrap --variant=minbase $codename $boot $mirror"; }
    unmount_under "$boot" || fail "unmount what debootstrap left mounted in $boot"
    tar -C "$boot" -cf "$tarball.part" . || fail "tar $boot"
    mv "$tarball.part" "$tarball"
    remove_dir "$boot" || fail "delete $boot"
    echo "check-deb: debootstrap and tarball in $((SECONDS - t0)) s, $(du -h "$tarball" | cut -f1)" >&2
  fi

  say "a fresh Debian 12 root from $tarball"
  root=$(mktemp -d "$cache/root.XXXXXX")
  roots+=("$root")
  tar -C "$root" -xf "$tarball" || fail "tar -xf $tarball"
  rm -f "$root"/etc/apt/sources.list "$root"/etc/apt/sources.list.d/*
  awk '{k = $1 " " $2; c[k] = c[k] " " $3} END {for (k in c) print "deb " k c[k]}' <<<"$entries" |
    sort >"$root/etc/apt/sources.list"
  sed 's/^/check-deb: sources.list: /' "$root/etc/apt/sources.list" >&2
  cp -L /etc/resolv.conf "$root/etc/resolv.conf" || fail "copy /etc/resolv.conf"
  touch "$root$marker"
  mkdir -p "$cache/apt-archives/partial"
  mount -t proc proc "$root/proc" || fail "mount /proc in $root"
  mount --bind /dev "$root/dev" || fail "mount --bind /dev in $root"
  mount --bind "$cache/apt-archives" "$root/var/cache/apt/archives" ||
    fail "mount --bind $cache/apt-archives in $root"
  inner=$root/tmp/csc3d-check
  mkdir -p "$inner/scripts" "$inner/tests/ompl"
  cp scripts/check-deb.sh "$inner/scripts/"
  cp -r tests/ompl/package_consumer "$inner/tests/ompl/"
  cp "$deb" "$inner/"
  chmod -R a+rX "$inner"

  say "in the fresh root"
  chroot "$root" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
      HOME=/root LANG=C.UTF-8 JOBS="${JOBS:-$(nproc)}" \
      /bin/bash /tmp/csc3d-check/scripts/check-deb.sh --in-root ||
    { step="in the fresh root: $(cat "$inner/failed-step" 2>/dev/null || echo "chroot")"
      fail "chroot $root /tmp/csc3d-check/scripts/check-deb.sh --in-root"; }
}

case "$mode" in
  host)
    build_package
    say "apt-get install the package"
    if dpkg-query -W -f='${Status}' csc3d 2>/dev/null | grep -q "install ok installed"; then
      echo "check-deb: csc3d $(dpkg-query -W -f='${Version}' csc3d) was installed: replaced by this one" >&2
    fi
    installed=1
    # --reinstall: the package just built even when the same version is installed.
    DEBIAN_FRONTEND=noninteractive apt-get install -y --reinstall "$deb" >"$tmp/apt.log" 2>&1 ||
      { cat "$tmp/apt.log" >&2; fail "apt-get install -y $deb"; }
    ;;
  fresh)
    build_package
    check_in_fresh_root
    exit 0
    ;;
  in-root)
    debs=("$src"/csc3d_*.deb)
    deb=${debs[0]}
    echo "check-deb: $(dpkg-query -W -f='${Package}\n' | wc -l) packages in the root before" >&2
    say "apt-get update in the fresh root"
    apt-get update >"$tmp/apt-update.log" 2>&1 || { cat "$tmp/apt-update.log" >&2; fail "apt-get update"; }
    say "apt-get install the package, build-essential and cmake in the fresh root"
    # No Recommends: they could hide a package missing from Depends.
    (cd "$src" && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
       "./$(basename "$deb")" build-essential cmake) >"$tmp/apt.log" 2>&1 ||
      { cat "$tmp/apt.log" >&2; fail "apt-get install -y ./$(basename "$deb") build-essential cmake"; }
    echo "check-deb: $(grep -c '^Setting up ' "$tmp/apt.log") packages installed in ${SECONDS} s, $(dpkg-query -W -f='${Package}\n' | wc -l) in the root" >&2
    ;;
esac

say "the files of the package"
files=$(dpkg -L csc3d)
multiarch=$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || gcc -print-multiarch)
for f in /usr/include/csc3d/core/CSCSolver.h /usr/include/csc3d/ompl/Plugin.h \
         /usr/include/csc3d/world/World.h \
         /usr/lib/"$multiarch"/libcsc3d_core.a /usr/lib/"$multiarch"/libcsc3d_ompl.a \
         /usr/lib/"$multiarch"/libcsc3d_world.a /usr/lib/"$multiarch"/libcsc3d_mission.a \
         /usr/lib/"$multiarch"/libcsc3d_flight.a /usr/lib/"$multiarch"/libcsc3d_report.a \
         /usr/lib/"$multiarch"/cmake/csc3d/csc3dConfig.cmake \
         /usr/lib/"$multiarch"/cmake/csc3d/csc3dConfigVersion.cmake \
         /usr/lib/"$multiarch"/cmake/csc3d/csc3dTargets.cmake \
         /usr/lib/"$multiarch"/cmake/csc3d/csc3dOMPLTarget.cmake \
         /usr/bin/csc3d /usr/lib/python3/dist-packages/csc3d/__init__.py; do
  grep -qxF "$f" <<<"$files" || fail "dpkg -L csc3d does not list $f"
  [ -e "$f" ] || fail "$f is listed but not installed"
done
module=$(grep -E '^/usr/lib/python3/dist-packages/csc3d/_csc3d\..*\.so$' <<<"$files") ||
  fail "dpkg -L csc3d lists no /usr/lib/python3/dist-packages/csc3d/_csc3d*.so"
if grep -E '^/usr/local|/build-deb/|/work/' <<<"$files"; then
  fail "the package has files outside /usr or from the build tree (above)"
fi

# Everything below runs in the temporary directory, with no path into the tree.
cd "$tmp"
unset PYTHONPATH CMAKE_PREFIX_PATH

say "an outside CMake project: tests/ompl/package_consumer"
cp -r "$src/tests/ompl/package_consumer" consumer
cmake -S consumer -B consumer-build -DCMAKE_BUILD_TYPE=Release >consumer.log 2>&1 ||
  { cat consumer.log >&2; fail "configure the consumer (find_package(csc3d COMPONENTS core ompl world_ompl))"; }
cmake --build consumer-build -j"${JOBS:-$(nproc)}" >>consumer.log 2>&1 ||
  { tail -n 50 consumer.log >&2; fail "build the consumer"; }
out=$(consumer-build/csc3d_consumer) || fail "run csc3d_consumer"
grep -q "Found a path" <<<"$out" || fail "csc3d_consumer found no path: $out"
echo "check-deb: csc3d_consumer: $(grep -m 1 "Found a path" <<<"$out")" >&2
out=$(consumer-build/csc3d_world_consumer) || fail "run csc3d_world_consumer"
grep -q "The world check stops the path" <<<"$out" || fail "csc3d_world_consumer: $out"
echo "check-deb: csc3d_world_consumer: $out" >&2

say "an outside CMake project with every component"
mkdir all
cat >all/CMakeLists.txt <<'EOF'
cmake_minimum_required(VERSION 3.16)
project(csc3d_all LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(csc3d 0.1 CONFIG REQUIRED)
foreach(c core ompl world world_ompl mission flight report)
  if(NOT csc3d_${c}_FOUND)
    message(FATAL_ERROR "component ${c} not found")
  endif()
endforeach()
add_executable(csc3d_all main.cpp)
target_link_libraries(csc3d_all PRIVATE csc3d::report csc3d::world_ompl)
EOF
cat >all/main.cpp <<'EOF'
#include <csc3d/core/CSCSolver.h>
#include <csc3d/core/Vehicle.h>
#include <csc3d/world/World.h>
#include <iostream>
int main()
{
    csc3d::World world;
    world.addBuilding("tower", Eigen::Vector2d(150, 0), 40.0, 200.0);
    const csc3d::Configuration a(Eigen::Vector3d(0, 0, 50), Eigen::Vector3d(1, 0, 0));
    const csc3d::Configuration b(Eigen::Vector3d(300, 0, 50), Eigen::Vector3d(1, 0, 0));
    const csc3d::CSCPath path = csc3d::CSCSolver(csc3d::RadiusModel::planeDependent(csc3d::Vehicle())).solveShortest(a, b);
    std::cout << (path.ok() && !world.checkPath(path).valid ? "blocked" : "not blocked") << std::endl;
    return 0;
}
EOF
cmake -S all -B all-build -DCMAKE_BUILD_TYPE=Release >all.log 2>&1 ||
  { cat all.log >&2; fail "configure the project of every component (find_package(csc3d))"; }
cmake --build all-build >>all.log 2>&1 || { tail -n 50 all.log >&2; fail "build the project of every component"; }
out=$(all-build/csc3d_all) || fail "run csc3d_all"
[ "$out" = "blocked" ] || fail "csc3d_all: the tower does not block the straight path ($out)"
echo "check-deb: csc3d_all: the tower blocks the straight path" >&2

say "the program csc3d from PATH"
[ "$(command -v csc3d)" = /usr/bin/csc3d ] || fail "csc3d on PATH is '$(command -v csc3d || true)', not /usr/bin/csc3d"
csc3d --help >/dev/null || fail "csc3d --help"
out=$(csc3d solve --start 0,0,0,1,0,0 --goal 300,200,30,0,1,0) || fail "csc3d solve"
grep -q '\*' <<<"$out" || fail "csc3d solve marked no shortest valid path: $out"
echo "check-deb: csc3d --version: $(csc3d --version)" >&2

say "the Python module with /usr/bin/python3"
/usr/bin/python3 -c '
import csc3d, sys
assert csc3d.__file__.startswith("/usr/lib/python3/dist-packages/csc3d/"), csc3d.__file__
p = csc3d.solve_shortest(csc3d.Configuration([0, 0, 0], [1, 0, 0]),
                         csc3d.Configuration([300, 200, 30], [0, 1, 0]))
assert isinstance(p, csc3d.Path) and p.ok and p.status == "ok", p
assert 361.8 < p.length < 1000, p.length
s = p.samples(10)
assert s.shape == (10, 6) and abs(s[-1][:3] - [300, 200, 30]).max() < 1e-6, s
print("check-deb: python3: %s from %s" % (p, csc3d.__file__), file=sys.stderr)
' || fail "python3 -c 'import csc3d; csc3d.solve_shortest(...)'"

say "the Debian packages used are reached from Depends"
# The files the consumer builds read (headers from the compilers' dependency files, libraries
# from the link lines, CMake packages from the caches), the shared libraries the program and the
# module load, and the Python modules the solve imported.
used=$tmp/used-files
{
  cat consumer-build/CMakeFiles/*.dir/*.o.d all-build/CMakeFiles/*.dir/*.o.d 2>/dev/null |
    tr ' \\' '\n\n' | grep -E '^/(usr|lib)' || true
  cat consumer-build/CMakeFiles/*.dir/link.txt all-build/CMakeFiles/*.dir/link.txt |
    tr ' ' '\n' | grep -E '^/(usr|lib)' || true
  cat consumer-build/CMakeCache.txt all-build/CMakeCache.txt | sed -n 's/^[A-Za-z0-9_-]*_DIR:[A-Z]*=//p' |
    grep -E '^/(usr|lib)' | while read -r d; do ls "$d"/*.cmake 2>/dev/null; done || true
  ldd /usr/bin/csc3d "$module" | awk '$3 ~ /^\// {print $3}'
  /usr/bin/python3 -c '
import sys
before = set(sys.modules)
import csc3d
csc3d.solve_shortest(csc3d.Configuration([0, 0, 0], [1, 0, 0]), csc3d.Configuration([300, 0, 0], [1, 0, 0]))
for name in set(sys.modules) - before:
    f = getattr(sys.modules[name], "__file__", None)
    if f: print(f)'
} | sort -u >"$used"
[ -s "$used" ] || fail "found no files used by the builds (dependency files missing?)"
# Their packages (dpkg -S; a path through a symbolic link is tried as its target too).
xargs -a "$used" dpkg -S >"$tmp/owned" 2>/dev/null || true
sed 's|^[^/]*: /|/|' "$tmp/owned" | sort -u | comm -23 "$used" - >"$tmp/unowned-links"
: >"$tmp/unowned"
while read -r f; do
  dpkg -S "$(readlink -f "$f")" >>"$tmp/owned" 2>/dev/null || echo "$f" >>"$tmp/unowned"
done <"$tmp/unowned-links"
grep -v '^diversion ' "$tmp/owned" | sed 's/: \/.*//; s/, .*//; s/:[a-z0-9]*$//' | sort -u >"$tmp/owners"
reach() {
  apt-cache depends --recurse --installed --no-recommends --no-suggests --no-conflicts \
    --no-breaks --no-replaces --no-enhances "$@" | grep -v '^[ <]' | sed 's/:.*//' | sort -u
}
reach csc3d >"$tmp/reached"
reach build-essential cmake >"$tmp/toolchain"
missing=$(sort -u "$tmp/reached" "$tmp/toolchain" | comm -23 "$tmp/owners" -)
# Debian's OMPL 1.5 lists Boost libraries in OMPL_LIBRARIES by their development symlinks:
# linked when installed, left out when not (cmake/csc3dOMPLTarget.cmake). Such a package is not
# needed if the consumer links and runs without those files.
unneeded=()
real_missing=()
for p in $missing; do
  pfiles=$(dpkg -L "$p" | grep -xFf - "$used" || true)
  if [[ "$p" =~ ^libboost-.*-dev$ ]] && ! grep -qvE '/libboost_[a-z_]+\.so$' <<<"$pfiles"; then
    unneeded+=($pfiles)
  else
    real_missing+=("$p")
  fi
done
if [ ${#real_missing[@]} -gt 0 ]; then
  for p in "${real_missing[@]}"; do
    echo "check-deb: $p, e.g. $(dpkg -L "$p" | grep -xFf - "$used" | head -n 1), is used but not depended on" >&2
  done
  fail "the Depends of csc3d do not reach every package used (above)"
fi
if [ ${#unneeded[@]} -gt 0 ]; then
  say "the consumer without ${unneeded[*]}"
  for t in csc3d_consumer csc3d_world_consumer; do
    cmd=$(cat consumer-build/CMakeFiles/$t.dir/link.txt)
    for f in "${unneeded[@]}"; do cmd=${cmd//" $f"/}; done
    rm -f consumer-build/$t
    (cd consumer-build && eval "$cmd") || fail "link $t without ${unneeded[*]}"
    consumer-build/$t >/dev/null || fail "run $t linked without ${unneeded[*]}"
  done
  echo "check-deb: links and runs without them: their packages need not be installed" >&2
fi
echo "check-deb: $(wc -l <"$used") files used, from $(wc -l <"$tmp/owners") packages, each reached from Depends or not needed" >&2
echo "check-deb: the packages: $(tr '\n' ' ' <"$tmp/owners")" >&2
if [ -s "$tmp/unowned" ]; then
  echo "check-deb: files used that no package owns (not checked): $(tr '\n' ' ' <"$tmp/unowned")" >&2
fi

if [ "$keep" -eq 1 ]; then
  echo "check-deb: --keep: csc3d stays installed (apt-get remove csc3d removes it)" >&2
fi

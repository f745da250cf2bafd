#!/usr/bin/env bash
# A seed gives the same draws on every standard library: draws.cc (the draws of one synthetic
# run, through the engine's and the study's own draw functions) is built with g++ and libstdc++
# and with clang++ and libc++, and the two outputs must be the same byte for byte. The standard
# library's own distributions, printed by the same two builds (--std), must differ, or the
# comparison could not tell the libraries apart. clang and libc++ are needed (Debian: clang
# libc++-dev libc++abi-dev, in scripts/install-deps): without them the test fails, it does not
# skip. The compilers can be named with GXX and CLANGXX.
#
# usage: portable_seeds_test.sh SOURCE_DIR WORK_DIR
set -euo pipefail

source_dir=${1:?usage: portable_seeds_test.sh SOURCE_DIR WORK_DIR}
work=${2:?usage: portable_seeds_test.sh SOURCE_DIR WORK_DIR}
gxx=${GXX:-g++}
clangxx=${CLANGXX:-clang++}
packages="clang libc++-dev libc++abi-dev"
mkdir -p "$work"

fail() {
  echo "portable_seeds_test: FAIL: $*" >&2
  exit 1
}

command -v "$gxx" > /dev/null || fail "no $gxx (Debian: g++, in build-essential)"
command -v "$clangxx" > /dev/null ||
  fail "no $clangxx: install the Debian packages $packages (scripts/install-deps installs them)"

flags=(-std=c++20 -O2 -Wall -Wextra -Werror -I"$source_dir/engine/sim/include" -I"$source_dir/app")
"$gxx" "${flags[@]}" "$source_dir/tests/portable_seeds/draws.cc" -o "$work/draws-libstdc++" ||
  fail "$gxx could not build draws.cc"
if ! "$clangxx" -stdlib=libc++ "${flags[@]}" "$source_dir/tests/portable_seeds/draws.cc" \
     -o "$work/draws-libc++" 2> "$work/clang.log"; then
  cat "$work/clang.log" >&2
  if grep -q "file not found" "$work/clang.log"; then
    fail "$clangxx -stdlib=libc++ finds no libc++ headers: install the Debian packages $packages" \
         "(scripts/install-deps installs them)"
  fi
  fail "$clangxx -stdlib=libc++ could not build draws.cc (see above; it needs $packages)"
fi

# run BUILD NAME ARGS...: draws-BUILD ARGS into NAME.txt; each build says on stderr which
# library it has, and the libc++ one must really run on libc++
run() {
  local build=$1 name=$2
  shift 2
  "$work/draws-$build" "$@" > "$work/$name.txt" 2> "$work/$name.library" ||
    fail "draws-$build $* failed: $(cat "$work/$name.library")"
  grep -q "^standard library: $build " "$work/$name.library" ||
    fail "draws-$build: expected $build, got '$(cat "$work/$name.library")'"
}

for seed in 1 5; do
  run libstdc++ "libstdc++-seed$seed" "$seed"
  run libc++ "libc++-seed$seed" "$seed"
  lines=$(wc -l < "$work/libstdc++-seed$seed.txt")
  [ "$lines" -ge 500 ] || fail "seed $seed: $lines lines of draws, expected at least 500"
  if ! cmp -s "$work/libstdc++-seed$seed.txt" "$work/libc++-seed$seed.txt"; then
    diff "$work/libstdc++-seed$seed.txt" "$work/libc++-seed$seed.txt" | head -20 >&2
    fail "seed $seed: the draws differ between libstdc++ and libc++ (above: < libstdc++, > libc++)"
  fi
  echo "seed $seed: $lines lines of draws, the same under libstdc++ and libc++"
done

# the control: std::uniform_int_distribution, uniform_real_distribution and
# normal_distribution over the same engine are not the same on both
run libstdc++ libstdc++-std --std 1
run libc++ libc++-std --std 1
if cmp -s "$work/libstdc++-std.txt" "$work/libc++-std.txt"; then
  fail "the standard distributions gave the same draws under both libraries: this comparison" \
       "cannot show that the portable draws are what makes the two builds agree"
fi
echo "the standard library's own distributions differ between them, as expected"

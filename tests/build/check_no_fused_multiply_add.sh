#!/usr/bin/env bash
# Fails when the machine code of a library holds a fused multiply-add (vfmadd..., vfmsub...,
# vfnmadd..., vfmaddsub..., vfmsubadd...).  The DEM is built with -ffp-contract=off so that
# its scalar loops and its SIMD packs (sphere_pair_packs, the 2D force stage) round every
# product and sum the same way, which their bit-for-bit tests and the thread-count
# determinism rest on.  GCC's SLP vectoriser has been seen to fuse (c x - s z, s x + c z)
# into one vfmsubadd in spite of the flag; this check catches such code when it appears.
# Usage: check_no_fused_multiply_add.sh LIBRARY...
set -euo pipefail
status=0
for library in "$@"; do
  # awk keeps the first 20 and reads to the end (no early close of the pipe).
  fused=$(objdump -d --no-show-raw-insn -C "$library" |
    awk '/^[0-9a-f]+ <.*>:$/ { fn = $0 }
         /\tvfn?m(add|sub)/ { if (++n <= 20) { print fn; print "    " $0 } }
         END { if (n > 20) print "    ... " n " in all" }')
  if [[ -n "$fused" ]]; then
    echo "$library: fused multiply-add instructions (first ones, with their functions):"
    echo "$fused"
    status=1
  else
    echo "$library: no fused multiply-add"
  fi
done
exit "$status"

#!/usr/bin/env bash
# Side-by-side AIC benchmark: smartase (release, benches/aic.rs) and panelaero (PyPI), the
# same rectangular wing at Mach 0.5, 200 / 800 / 2000 boxes, one k and 17 k values; smartase
# also with the mirror split off ("direct") and for the pressures of 10 modes ("pressures").
# Each case runs in its own process under /usr/bin/time -v for the peak memory (max RSS).
# Usage: bash bench/aic_compare.sh [sizes...]   (default 200 800 2000)
# Needs: pip install panelaero; /usr/bin/time (Debian package `time`).
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=("${@:-200 800 2000}")
read -r -a sizes <<<"${sizes[*]}"
cargo bench --bench aic --no-run 2>&1 | tail -1
bin=${AIC_BIN:-$(ls -t target/release/deps/aic-* | grep -v "\.d$" | head -1)}
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg), nproc $(nproc)"
measure() {
  local out
  out=$( { /usr/bin/time -v "$@" 2>&1 1>&3 | grep -E "Maximum resident|User time|System time|Percent of CPU|Elapsed" ; } 3>&1 )
  echo "$out" | sed "s/^\s*//" | paste -sd";" -
}
for n in "${sizes[@]}"; do
  for kernel in quartic parabolic; do
    for nk in 1 17; do
      # The wing is mirror-symmetric: split into halves (default), solved whole as any
      # non-symmetric layout ("direct"), and the pressures of 10 modes by LU solves.
      for mode in "" direct pressures; do
        measure "$bin" --single "$n" "$kernel" "$nk" $mode
      done
      # panelaero with 17 k only at 200 boxes (it is 17 x the one-k time; 800 and 2000 would take 6 and 12+ min).
      if [[ $nk -eq 1 || $n -le 200 ]]; then
        measure python3 bench/aic_panelaero.py "$n" "$kernel" "$nk"
      fi
    done
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"

#!/usr/bin/env bash
# Runs Weka's J48 (C4.5 revision 8) on the ARFF folds `teachshow evaluate --out DIR` wrote, and prints
# pooled time-slice accuracy, class accuracy (mean per-class recall) and J48's own model-building time,
# so the two learners stand side by side on exactly the same slices. Needs Java and Weka
# (`apt-get install -y weka`); CI does not run it.
#
#   build/app/teachshow evaluate --out /tmp/eval        # our figures, and the folds
#   scripts/j48.sh /tmp/eval                             # J48 on the same folds
#   scripts/j48.sh /tmp/eval "weka.classifiers.meta.AdaBoostM1 -I 10 -W weka.classifiers.trees.J48"
set -euo pipefail
dir=${1:?usage: scripts/j48.sh EVAL_OUT_DIR [CLASSIFIER...]}
classifier=${2:-weka.classifiers.trees.J48 -C 0.25 -M 2}
jar=${WEKA_JAR:-/usr/share/java/weka.jar}
[ -f "$jar" ] || { echo "Weka is not installed ($jar); apt-get install -y weka" >&2; exit 1; }
for repdir in "$dir"/arff/*/; do
  rep=$(basename "$repdir")
  out=$(mktemp)
  for train in "$repdir"/fold-*-train.arff; do
    test=${train%-train.arff}-test.arff
    # shellcheck disable=SC2086
    java -Xmx2g -cp "$jar" $classifier -t "$train" -T "$test" -no-cv 2>&1 |
      awk '/Time taken to build model/ { print "TIME", $(NF-1) }
           /=== Confusion Matrix ===/ { block++; row = 0; next }
           block == 2 && /\|/ { row++; line = $0; sub(/\|.*/, "", line); print "ROW", row, line }' >>"$out"
  done
  awk -v rep="$rep" '
    $1 == "TIME" { t += $2 }
    $1 == "ROW" { r = $2; for (i = 3; i <= NF; i++) { m[r, i-2] += $i; if (i-2 > k) k = i-2 } if (r > k) k = r }
    END {
      for (r = 1; r <= k; r++) for (c = 1; c <= k; c++) { total += m[r, c]; if (r == c) right += m[r, c]; rowsum[r] += m[r, c] }
      for (r = 1; r <= k; r++) if (rowsum[r] > 0) { recall += m[r, r] / rowsum[r]; present++ }
      printf "%-7s J48: time-slice accuracy %.1f %%   class accuracy %.1f %%   training %.2f s in all (%d slices)\n",
             rep, 100 * right / total, 100 * recall / present, t, total
    }' "$out"
  rm -f "$out"
done

"""Parser speed: sentences per second, and our total time against spaCy's own ``nlp()`` time.

Inputs are the texts of the parser's test tables (tests/parser/cases/*.yaml).
Goal (issue 4): our preprocessing and rules add no more than 30 % to spaCy's
time on the same sentences. Run: ``.venv/bin/python bench/parse.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def load_texts() -> list[str]:
    """The input texts of the parser's test tables."""
    from dialogs.parser.lexicon import WordLoader   # "yes"/"no" stay words

    texts = []
    for path in sorted((ROOT / "tests" / "parser" / "cases").glob("*.yaml")):
        for case in yaml.load(path.read_text(encoding="utf-8"), Loader=WordLoader) or []:
            texts.append(str(case["text"]))
    return texts


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5, help="timed passes over the inputs (best is kept)")
    args = ap.parse_args()

    from dialogs.nlp import load_nlp
    from dialogs.parser import parse, parse_many
    from dialogs.parser.preprocess import preprocess

    nlp = load_nlp()
    texts = load_texts()
    pieces = [s for t in texts for s in preprocess(t).sentences]
    for t in texts[:20]:          # warm-up: lexicon, lookups, spaCy caches
        parse(t)

    def timed(fn) -> float:
        start = time.perf_counter()
        fn()
        return time.perf_counter() - start

    def best(fn) -> float:
        return min(timed(fn) for _ in range(args.repeat))

    def best_pair(a, b) -> tuple[float, float]:
        """Best times of ``a`` and ``b`` run alternately, so that a busy machine hits both alike."""
        ta, tb = [], []
        for _ in range(args.repeat):
            ta.append(timed(a))
            tb.append(timed(b))
        return min(ta), min(tb)

    spacy_one, ours_one = best_pair(lambda: [nlp(p) for p in pieces], lambda: [parse(t) for t in texts])
    spacy_batch, ours_batch = best_pair(lambda: list(nlp.pipe(pieces)), lambda: parse_many(texts))

    # Component times, measured on the same sentences (less sensitive to a busy machine).
    from dialogs.parser.analysis import analyse
    docs = [nlp(p) for p in pieces]
    t_pre = best(lambda: [preprocess(t) for t in texts])
    t_rules = best(lambda: [analyse(d, reparse=nlp) for d in docs])
    t_nlp = best(lambda: [nlp(p) for p in pieces])

    n = len(pieces)
    print(f"inputs: {len(texts)}  sentences after preprocessing: {n}  model: {nlp.meta.get('name')}")
    print(f"one at a time  parse(): {n / ours_one:8.1f} sentences/s   spaCy nlp(): {n / spacy_one:8.1f} sentences/s"
          f"   ratio ours/spaCy: {ours_one / spacy_one:.2f}")
    print(f"batched   parse_many(): {n / ours_batch:8.1f} sentences/s   spaCy pipe(): {n / spacy_batch:8.1f} sentences/s"
          f"   ratio ours/spaCy: {ours_batch / spacy_batch:.2f}")
    overhead = ours_one / spacy_one - 1
    print(f"end to end overhead (one at a time): {overhead * 100:+.0f} %")
    print(f"components: preprocessing {t_pre * 1000:.0f} ms, rules (with reparses) {t_rules * 1000:.0f} ms, "
          f"spaCy {t_nlp * 1000:.0f} ms  ->  rules + preprocessing add {(t_pre + t_rules) / t_nlp * 100:.0f} % "
          f"to spaCy's time (goal: <= 30 %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Parser speed: sentences per second, and our total time against spaCy's own ``nlp()`` time.

Inputs are the texts of the parser's test tables (tests/parser/cases/*.yaml and the blind cases of
tests/parser/blind/, blind2/ and blind3/). Goal (issue 4, kept by issue 11): our preprocessing and rules add no more than
30 % to spaCy's time on the same sentences.

Run: ``.venv/bin/python bench/parse.py [--repeat N] [--against REV]``. With ``--against`` the same
measures are taken on the parser of git revision REV too (extracted to a temporary folder), so
that a change prints its numbers before and after, measured in the same run.
"""

from __future__ import annotations

import argparse
import inspect
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def load_texts() -> list[str]:
    """The input texts of the parser's test tables."""
    from dialogs.language import WordLoader   # "yes"/"no" stay words

    texts = []
    for folder in ("cases", "blind", "blind2", "blind3"):
        for path in sorted((ROOT / "tests" / "parser" / folder).glob("*.yaml")):
            for case in yaml.load(path.read_text(encoding="utf-8"), Loader=WordLoader) or []:
                texts.append(str(case["text"]))
    return texts


def measure(texts: list[str], repeat: int) -> dict:
    """Times of the parser importable as ``dialogs`` (seconds, best of ``repeat``)."""
    from dialogs.nlp import load_nlp
    from dialogs.parser import parse, parse_many
    from dialogs.parser.analysis import analyse
    from dialogs.parser.preprocess import preprocess

    nlp = load_nlp()
    try:
        from dialogs.language import load_language
        lex = load_language().lexicon
    except ImportError:          # a parser from before the language data moved
        lex = None
    with_lex = lex is not None and len(inspect.signature(preprocess).parameters) > 1
    pre = (lambda t: preprocess(t, lex)) if with_lex else preprocess
    one = (lambda t: parse(t, lex)) if with_lex else parse
    many = (lambda ts: parse_many(ts, lex)) if with_lex else parse_many
    rules = (lambda d: analyse(d, lex, reparse=nlp)) if with_lex else (lambda d: analyse(d, reparse=nlp))
    pieces = [s for t in texts for s in pre(t).sentences]
    for t in texts[:20]:          # warm-up: lexicon, lookups, spaCy caches
        one(t)

    def timed(fn) -> float:
        start = time.perf_counter()
        fn()
        return time.perf_counter() - start

    def best(fn) -> float:
        return min(timed(fn) for _ in range(repeat))

    def best_pair(a, b) -> tuple[float, float]:
        """Best times of ``a`` and ``b`` run alternately, so that a busy machine hits both alike."""
        ta, tb = [], []
        for _ in range(repeat):
            ta.append(timed(a))
            tb.append(timed(b))
        return min(ta), min(tb)

    spacy_one, ours_one = best_pair(lambda: [nlp(p) for p in pieces], lambda: [one(t) for t in texts])
    spacy_batch, ours_batch = best_pair(lambda: list(nlp.pipe(pieces)), lambda: many(texts))
    docs = [nlp(p) for p in pieces]
    return {"inputs": len(texts), "sentences": len(pieces), "model": nlp.meta.get("name"),
            "spacy_one": spacy_one, "ours_one": ours_one, "spacy_batch": spacy_batch, "ours_batch": ours_batch,
            "pre": best(lambda: [pre(t) for t in texts]), "rules": best(lambda: [rules(d) for d in docs]),
            "nlp": best(lambda: [nlp(p) for p in pieces])}


def report(m: dict, title: str) -> None:
    n = m["sentences"]
    print(f"{title}: inputs {m['inputs']}, sentences after preprocessing {n}, model {m['model']}")
    print(f"  one at a time  parse(): {n / m['ours_one']:8.1f} sentences/s   spaCy nlp(): "
          f"{n / m['spacy_one']:8.1f} sentences/s   ratio ours/spaCy: {m['ours_one'] / m['spacy_one']:.2f}")
    print(f"  batched   parse_many(): {n / m['ours_batch']:8.1f} sentences/s   spaCy pipe(): "
          f"{n / m['spacy_batch']:8.1f} sentences/s   ratio ours/spaCy: {m['ours_batch'] / m['spacy_batch']:.2f}")
    print(f"  end to end overhead (one at a time): {(m['ours_one'] / m['spacy_one'] - 1) * 100:+.0f} %")
    print(f"  components: preprocessing {m['pre'] * 1000:.0f} ms, rules (with reparses) {m['rules'] * 1000:.0f} ms, "
          f"spaCy {m['nlp'] * 1000:.0f} ms  ->  rules + preprocessing add "
          f"{(m['pre'] + m['rules']) / m['nlp'] * 100:.0f} % to spaCy's time (goal: <= 30 %)")


def _other_revision(rev: str, texts: list[str], repeat: int) -> dict:
    """The measures of the parser of git revision ``rev``, in a subprocess importing it."""
    with tempfile.TemporaryDirectory() as tmp:
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev, "dialogs", "action_library"],
                                 capture_output=True, check=True).stdout
        subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
        code = ("import json, sys; sys.path.insert(0, sys.argv[1]); sys.path.insert(1, sys.argv[2]);"
                "import parse as bench; texts = json.load(sys.stdin);"
                "print(json.dumps(bench.measure(texts, int(sys.argv[3]))))")
        out = subprocess.run([sys.executable, "-c", code, tmp, str(ROOT / "bench"), str(repeat)],
                             input=json.dumps(texts), capture_output=True, text=True, check=True, cwd=tmp)
        return json.loads(out.stdout.strip().splitlines()[-1])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5, help="timed passes over the inputs (best is kept)")
    ap.add_argument("--against", metavar="REV", help="also measure the parser of this git revision (before)")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT))
    texts = load_texts()
    if args.against:
        report(_other_revision(args.against, texts, args.repeat), f"before ({args.against})")
    report(measure(texts, args.repeat), "after (this tree)" if args.against else "this tree")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The evaluation harness (``dialogs eval``): corpus files played against the real pipeline and KB.

``corpus`` reads and validates files (``docs/spec/corpus-format.md``),
``patterns`` matches statements and patterns, ``runner`` plays cases and checks
expectations, ``report`` builds the JSON report, ``cli`` is the command line;
``instrument`` (a timing/recording KB proxy) serves ``dialogs chat --debug`` and
``bench/dialogue.py``.
"""

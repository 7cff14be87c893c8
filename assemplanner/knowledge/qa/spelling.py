"""Typos in a question ("wich step", "what do we finsh with", "direct succesors"), corrected against known words.

The known words are the grammar's own (every word of grammar.json) and the knowledge base's (its
operation, part and tool names, descriptions, kinds and product IDs). A word that is neither, one
edit away (a letter wrong or missing, or two swapped; not the first letter, and never a known word
made shorter) from exactly one known word, is read as that word.
Short words (four letters) are corrected only to a question's core words ("wich" -> "which"),
since a short real word is often one edit from another ("seal", "sell"). Words with digits (IDs)
are never touched.
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Iterable

from assemplanner.knowledge.qa.text import stem

_LETTERS = "abcdefghijklmnopqrstuvwxyz"
# Ordinary words a question holds that the grammar table need not list: never corrected ("three" is no "there").
ENGLISH = frozenset("""
one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen seventeen eighteen
nineteen twenty first second third fourth fifth sixth seventh eighth ninth tenth eleventh twelfth around about
above below under over their there these those then than them they this that with without within while whole
""".split())
CORE = frozenset("which what when where first last next step steps tool tools part parts time long many".split())


@lru_cache(maxsize=1)
def grammar_words() -> frozenset[str]:
    from assemplanner.knowledge.qa.grammar import _FILE

    text = _FILE.read_text(encoding="utf-8").lower()
    text = re.sub(r"\\\\[a-z]", " ", text)  # regex escapes (\\b, \\s) are not words
    return frozenset(re.findall(r"[a-z]{3,}", text))


def _edits(word: str) -> set[str]:
    splits = [(word[:i], word[i:]) for i in range(len(word) + 1)]
    deletes = {a + b[1:] for a, b in splits if b}
    swaps = {a + b[1] + b[0] + b[2:] for a, b in splits if len(b) > 1}
    replaces = {a + c + b[1:] for a, b in splits if b for c in _LETTERS}
    inserts = {a + c + b for a, b in splits for c in _LETTERS}
    return deletes | swaps | replaces | inserts


@lru_cache(maxsize=4)
def _lexicon(vocab: frozenset[str]) -> tuple[frozenset[str], frozenset[str]]:
    """Every known word and every known stem, for one knowledge base's vocabulary (built once, not per question)."""
    lexicon = grammar_words() | vocab | ENGLISH
    return lexicon, frozenset(stem(x) for x in lexicon)


def correct(low: str, known: Iterable[str] = ()) -> str:
    """The lower-case question with each typo replaced by the one known word it is one edit from."""
    vocab = known if isinstance(known, frozenset) else frozenset(known)
    lexicon, stems = _lexicon(vocab)

    def fix(m: "re.Match[str]") -> str:
        w = m.group(0)
        if len(w) < 4 or w in lexicon or stem(w) in stems:  # "fitting" is "fit", no typo of "kitting"
            return w
        # A typo drops, swaps or mistypes a letter, and rarely the first: "around" is no typo of "round".
        near = {x for x in _edits(w) & lexicon if len(x) >= len(w) and x[0] == w[0]}
        # a letter mistyped (same length) only into a knowledge-base or core word: "wound" is no "would"
        near = {x for x in near if len(x) > len(w) or x in vocab or x in CORE or sorted(x) == sorted(w)}
        if len(w) == 4:
            near &= CORE
        if len(near) > 1:
            near &= CORE | vocab  # prefer a core or knowledge-base word
        return near.pop() if len(near) == 1 else w

    return re.sub(r"(?<![\w-])[a-z]+(?![\w-])", fix, low)

"""Words: the crude stemming, canonical forms and phrase patterns every question family shares, and sentence helpers."""

from __future__ import annotations

import re
from typing import Optional


# A part number as the documents write it ("p17", "p-204"), as a whole token.
PART_NUMBER = re.compile(r"(?<![\w-])p-?\d{2,}(?![\w-])")

STOP = {"the", "a", "an", "of", "for", "in", "on", "step", "operation", "process", "is", "done", "performed", "that", "which"}


def canon(text: str) -> str:
    return " ".join(re.sub(r"[^a-z0-9]+", " ", text.lower().replace("-", " ")).split())


def stem(word: str) -> str:
    """A crude English stem, enough to match 'marking'/'mark', 'cores'/'core', 'fitted'/'fit'."""
    w = word
    if len(w) > 7 and w.endswith("ation"):  # "installation" -> "install"
        return w[:-5]
    if len(w) > 6 and w.endswith("ion") and w[-4] in "ct":  # "inspection" -> "inspect"
        return w[:-3]
    if len(w) > 5 and w.endswith("ing") and re.search(r"[aeiouy]", w[:-3]):  # not "spring", "string"
        w = w[:-3]
    elif len(w) > 4 and w.endswith("ed") and not w.endswith("eed"):  # not "bleed", "feed"
        w = w[:-2]
    elif len(w) > 4 and w.endswith("ies"):
        return w[:-3] + "y"
    elif w.endswith(("ches", "shes", "sses", "xes", "zes")):
        return w[:-2]
    elif len(w) > 3 and w.endswith("s") and not w.endswith("ss"):
        return w[:-1]
    else:
        return w
    if len(w) > 2 and w[-1] == w[-2] and w[-1] in "bdgmnpt":  # "fitted" -> "fitt" -> "fit"
        w = w[:-1]
    return w


# Short forms engineers write for the documents' words ("hex nuts" for "hexagon nuts").
ABBREVIATIONS = {"hex": "hexagon", "assy": "assembly", "conn": "connector", "ctrl": "control", "temp": "temperature", "diff": "differential",
                 # irregular past forms: "the brake is bled" names "Bleed brake"
                 "bled": "bleed", "fed": "feed", "held": "hold", "wound": "wind", "bent": "bend", "bound": "bind",
                 "spun": "spin", "laid": "lay", "stuck": "stick", "hung": "hang", "ground": "grind", "struck": "strike"}


def singular(text: str) -> str:
    """The canonical words with a plain plural dropped ("clock springs" -> "clock spring", "bushes" -> "bush", not
    "glass" or "bus")."""
    return " ".join(w[:-2] if len(w) > 4 and w.endswith(("ches", "shes", "sses", "xes", "zes"))
                    else w[:-1] if len(w) > 3 and w.endswith("s") and not w.endswith("ss") else w for w in canon(text).split())


def longest_first(words) -> list[str]:
    """Longest first, ties alphabetical: the order a set of names is tried in, the same in every run (a set's own
    order changes with the interpreter's hash seed)."""
    return sorted(words, key=lambda w: (-len(w), w))


def word_match(asked: str, word: str) -> bool:
    """'installation' names 'install', 'marking' names 'mark': shared stems of four letters or more."""
    a, w = stem(ABBREVIATIONS.get(asked, asked)), stem(ABBREVIATIONS.get(word, word))
    if a == w or a + "e" == w or w + "e" == a:  # "wiring" names "wire"
        return True
    if (asked.endswith("ing") and w == a + "er") or (word.endswith("ing") and a == w + "er"):
        return True  # "the felt lining" names the "flocking liner"
    short, long_ = sorted((a, w), key=len)
    # a longer word it begins ("lubricat" of "lubrication"), not another word ("pressurised" is no "press",
    # "spindle" no "spin", "handle" no "hand", "discharge" no "disc": no ending starts with an h)
    return len(short) >= 4 and long_.startswith(short) and not long_[len(short):].startswith(("ur", "le", "dle", "h"))


def feature_words(feature: str) -> list[str]:
    """The stems of a feature's words ('laser marking' -> ['laser', 'mark'])."""
    words = [w for w in re.split(r"[^a-z0-9]+", feature.lower()) if w and w not in STOP and w not in ("and", "or", "with", "to")]
    return [stem(w) for w in words[:6]]


SUFFIX = r"(?:s|es|ed|d|ing|ings|e|er|ers|ion|ions|ation|ations)?"


def word_pattern(stem: str) -> str:
    """A stem as a whole word with its usual endings: 'press' matches 'pressing', not 'pressure'."""
    return r"\b" + re.escape(stem) + re.escape(stem[-1]) + "?" + SUFFIX + r"\b"


def phrase_pattern(stems: list[str]) -> Optional["re.Pattern[str]"]:
    """The stems as a phrase: whole words, in order, at most two other words between two of them."""
    if not stems:
        return None
    gap = r"(?:[\s-]+\w+){0,2}[\s-]+"
    return re.compile(gap.join(word_pattern(w) for w in stems), re.IGNORECASE)


def code_number(code: str) -> Optional[int]:
    m = re.search(r"\d+", code)
    return int(m.group(0)) if m else None


def join(items: list[str]) -> str:
    items = [i for i in items if i]
    if len(items) <= 1:
        return "".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else f"{x:g}"


def cap(text: str) -> str:
    return text[:1].upper() + text[1:]


def lower_first(text: str) -> str:
    return "step" + text[4:] if text.startswith("Step") else text


def natural(text: str) -> tuple:
    return tuple(int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text.lower()))


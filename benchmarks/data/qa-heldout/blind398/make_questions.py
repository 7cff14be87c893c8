"""Write questions.jsonl of the blind398 held-out set (run from this folder).

    python make_questions.py

Every expectation follows the committed documents as `kb show <ID> --json` reads them
(times in seconds as stored). Products are matched by whole-word ID or their kind.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

KIND = {
    "sdr4": "tandem shower door roller",
    "msp2": "magnetic shower seal",
    "mcs9": "magnetic corner seal",
    "bgr6": "bottom guide roller",
}


def prod(p: str) -> str:
    return rf"(\b{p}\b|{KIND[p]})"


def products(*ps: str) -> dict:
    """An answer naming every product in ps (by ID or kind) and none of the others."""
    pat = "(?s)" + "".join(f"(?=.*{prod(p)})" for p in ps)
    others = [o for o in KIND if o not in ps]
    none = others + [KIND[o] for o in others]
    out = {"pattern": pat}
    if none:
        out["none"] = none
    return out


def n(k: int, word: str) -> dict:
    return {"pattern": rf"\b{k}\b|\b{word}\b"}


SDR4_TOOLS = ["roller fixture", "arbor press", "hex key", "cam spanner", "torque wrench", "clip pliers",
              "roller test rig"]
MSP2_TOOLS = ["profile cutter", "insertion roller", "rubber mallet", "arbor press", "pull gauge", "label printer"]
MCS9_TOOLS = ["mitre cutter", "insertion roller", "rubber mallet", "tape applicator", "arbor press", "pull gauge",
              "feeler gauge"]
BGR6_TOOLS = ["bracket nest", "arbor press", "hex key", "torque wrench", "clip pliers", "roller test rig"]

Q = [
    # first_last
    ("first_last", "whats the first thing u do on sdr4", {"all": ["Clamp roller housing"]}),
    ("first_last", "sdr4 final step pls", {"all": ["Roll test"]}),
    ("first_last", "msp2 where do i start", {"all": ["Cut seal profile"]}),
    ("first_last", "what do we end the magnetic shower seal with", {"all": ["Label and bag"]}),
    ("first_last", "mcs9 wats the last op", {"all": ["Final inspection"]}),
    ("first_last", "bottom guide roller, first job on it?", {"all": ["Place guide bracket"]}),
    # product_tools
    ("product_tools", "what tools do i need for sdr4", {"all": SDR4_TOOLS}),
    ("product_tools", "tool list for the magnetic shower seal", {"all": MSP2_TOOLS}),
    ("product_tools", "mcs9 - which tools go on the station", {"all": MCS9_TOOLS}),
    ("product_tools", "gimme every tool for bgr6", {"all": BGR6_TOOLS}),
    ("product_tools", "which gauges get used on the corner seal mcs9", {"all": ["pull gauge", "feeler gauge"]}),
    # product_parts
    ("product_parts", "all the part numbers for sdr4",
     {"ids": ["p11980", "p11981", "p11982", "p11983", "p11984", "p11985", "p11986", "p11987"]}),
    ("product_parts", "parts list msp2", {"ids": ["p11990", "p11991", "p11992", "p11993"]}),
    ("product_parts", "what parts go into the magnetic corner seal",
     {"ids": ["p11997", "p11991", "p11998", "p11999", "p11992"]}),
    ("product_parts", "bgr6 bom", {"ids": ["p11988", "p11989", "p11981", "p11994", "p11995", "p11996"]}),
    # before_after
    ("before_after", "on sdr4 what has to be done before the anti-lift clip goes on",
     {"all": ["Mount wheels", "Insert glass clamp bolt"], "none": ["Roll test"]}),
    ("before_after", "sdr4 does the eccentric cam need the wheel bearings pressed first", {"yes": False}),
    ("before_after", "whats right after mounting the wheels on the tandem roller",
     {"all": ["Snap anti-lift clip"], "none": ["Fit eccentric cam"]}),
    ("before_after", "mcs9 what has to be finished b4 the pull test",
     {"all": ["Apply adhesive tape", "Fit end caps"], "none": ["Final inspection"]}),
    ("before_after", "mcs9 everything that needs to happen before op 50, the whole chain",
     {"all": ["Cut corner profiles", "Insert magnet strips", "Join with corner connector"],
      "none": ["Apply adhesive tape", "Final inspection"]}),
    ("before_after", "msp2 whats next once the drip fin is in", {"all": ["Press end caps"], "none": ["Cut seal profile"]}),
    ("before_after", "bgr6 all the steps that come before tightening the lock nut",
     {"all": ["Place guide bracket", "Press wheel bearing", "Fit shoulder screw"],
      "none": ["Clip cover cap", "Spin check"]}),
    # times
    ("times", "how long is step 2 on sdr4", {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    ("times", "sdr4 total time start to finish", {"pattern": r"\b385\b|\b6 ?min\w*,? (and )?25"}),
    ("times", "how long does the magnet pull test take on msp2", {"pattern": r"\b90\b|\b1[.,]5 ?min"}),
    ("times", "msp2 whole thing how long", {"pattern": r"\b265\b|\b4 ?min\w*,? (and )?25"}),
    ("times", "bgr6 step 6 time?", {"pattern": r"\b45\b"}),
    ("times", "total cycle for the bottom guide roller", {"pattern": r"\b160\b|\b2 ?min\w*,? (and )?40"}),
    ("times", "time for putting the wheels on there axles, tandem roller", {"pattern": r"\b50\b"}),
    # counts
    ("counts", "how many steps in sdr4", n(7, "seven")),
    ("counts", "msp2 number of operations", n(6, "six")),
    ("counts", "how many tools does mcs9 use", n(7, "seven")),
    ("counts", "how many diffrent parts in bgr6", n(6, "six")),
    ("counts", "how many ball bearings go in one sdr4", n(4, "four")),
    ("counts", "mcs9 how many different part numbers", n(5, "five")),
    # products_using
    ("products_using", "which products use the arbor press", products("sdr4", "msp2", "mcs9", "bgr6")),
    ("products_using", "what products need a hex key", products("sdr4", "bgr6")),
    ("products_using", "pull gauge is used on which products", products("msp2", "mcs9")),
    ("products_using", "which products have p11981 in them", products("sdr4", "bgr6")),
    ("products_using", "p11992 goes in what products", products("msp2", "mcs9")),
    ("products_using", "where do we use the insertion roller", products("msp2", "mcs9")),
    # loose_step
    ("loose_step", "sdr4 the bit where the bolt goes thru the cam with the washers, which step is that",
     {"all": ["Insert glass clamp bolt"]}),
    ("loose_step", "msp2 when the magnet gets slid into the pocket what tool do i use", {"all": ["insertion roller"]}),
    ("loose_step", "mcs9 the step where the two pieces get joined into the corner", {"all": ["Join with corner connector"]}),
    ("loose_step", "bgr6 when u check the wheel for wobble whats the tool", {"all": ["roller test rig"]}),
    ("loose_step", "the tape that goes on the back of the corner seal, part number?", {"ids": ["p11999"]}),
    ("loose_step", "msp2 the labelling and bagging bit, how long", {"pattern": r"\b20\b"}),
    # part_ref
    ("part_ref", "what is p11984 for", {"all": ["eccentric cam"]}),
    ("part_ref", "how many p11986 per sdr4", n(2, "two")),
    ("part_ref", "p11991 how many on mcs9", n(2, "two")),
    ("part_ref", "which step uses p11995", {"all": ["Tighten lock nut"]}),
    ("part_ref", "p11997 what is it", {"all": ["corner seal profile"]}),
    # refuse
    ("refuse", "how long does mcs9 take in total", {"refuse": True}),
    ("refuse", "what torque for the glass clamp bolt on sdr4", {"refuse": True}),
    ("refuse", "whats the pull force spec for the magnet strip on msp2", {"refuse": True}),
    ("refuse", "who supplies the nylon roller wheels", {"refuse": True}),
    ("refuse", "how long is op 40 on the corner seal", {"refuse": True}),
    ("refuse", "whats the wheel diameter on bgr6", {"refuse": True}),
    ("refuse", "what does one sdr4 cost", {"refuse": True}),
    ("refuse", "which grease type do i put in the bgr6 wheel bore", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions")

"""Write questions.jsonl for the blind29 held-out set (run from this folder: python make_questions.py).

The expectations follow the committed documents in docs/ (the paper's data_connector.txt, cm1..cm19,
and kb/prv1.md, prv1) as `kb show` lists them. Times are seconds; counts use tolerant patterns;
part lists use `ids` (the exact set); "directly before/after" questions use `none` for steps that
must not be named. Product IDs are matched with word boundaries, since "cm1" is inside "cm13".
"""

import json
from pathlib import Path


def has(*products: str) -> str:
    """A pattern that every product ID appears as a whole word (in any order, across lines)."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)


def only(*products: str, among: tuple[str, ...]) -> dict:
    """The products in `products` are named, the others in `among` are not."""
    neg = [p for p in among if p not in products]
    pat = has(*products)
    if neg:
        pat += "(?!.*\\b(?:" + "|".join(neg) + r")\b)"
    return {"pattern": pat}


CONNECTORS = tuple(f"cm{i}" for i in range(1, 20))
ALL = CONNECTORS + ("prv1",)
PRV1_PARTS = [f"p{n}" for n in range(201, 213)]

Q: list[tuple[str, str, dict]] = [
    # ------------------------------------------------------------------ first_last (7)
    ("first_last", "What's the opening operation on connector cm1?", {"all": ["Install socket part"]}),
    ("first_last", "cm13 - what is the very last thing done before it leaves the station?",
     {"all": ["Withstand voltage test"]}),
    ("first_last", "Where does the cm16 process start? Which operation comes first?", {"all": ["Break off"]}),
    ("first_last", "first op for cm19", {"all": ["Carrier tape break-off"]}),
    ("first_last", "Could you tell me which operation closes out the cm14 routing?",
     {"all": ["Withstand voltage test"]}),
    ("first_last", "On the cm2 connector, what do the operators do first?", {"all": ["Install contact"]}),
    ("first_last", "Final operation of cm18?", {"all": ["High-pressure air blow"]}),
    # ------------------------------------------------------------------ product_tools (6)
    ("product_tools", "What tools do I need at the stations for the pressure reducing valve prv1?",
     {"all": ["O-ring tool", "pressing tool", "general tool", "thread tightening tool"]}),
    ("product_tools", "tooling list for cm16",
     {"all": ["hand press", "press-fit fixture", "rubber hammer", "soldering iron", "continuity tester"]}),
    ("product_tools", "Which gauges and test equipment does connector cm17 call for?",
     {"all": ["M6 go/no-go gauge", "test fixture", "DP series automatic inspection equipment"]}),
    ("product_tools", "I'm setting up the cm13 cell. Which tools have to be there?",
     {"all": ["electric screwdriver", "withstand voltage fixture"]}),
    ("product_tools", "equipment used on cm19?",
     {"all": ["hand press", "press head", "DP4SC0504", "test fixture"]}),
    ("product_tools", "What does cm2 use to press the contacts in?", {"all": ["automation equipment"]}),
    # ------------------------------------------------------------------ product_parts (5)
    ("product_parts", "Give me the bill of materials for the reducing valve, part numbers please.",
     {"ids": PRV1_PARTS}),
    ("product_parts", "Which part numbers go into connector cm1?",
     {"ids": ["p44", "p76", "p23", "p54", "p55", "p2", "p30", "p53", "p46", "p65", "p17"]}),
    ("product_parts", "parts for cm13", {"ids": ["p12", "p56", "p2", "p84"]}),
    ("product_parts", "Can you list every part number that appears in the cm4 process?",
     {"ids": ["p37", "p16", "p34", "p4", "p45"]}),
    ("product_parts", "What parts does cm14 consume, tooling with a part number included?",
     {"ids": ["p83", "p7", "p57", "p3", "p84", "p72", "p71", "p70"]}),
    # ------------------------------------------------------------------ before_after (9)
    ("before_after", "On prv1, which operations feed directly into op 50?",
     {"all": ["Install diaphragm", "Install spring seat"],
      "none": ["Tighten lock nut", "Install stem assembly", "Pre-tighten bonnet"]}),
    ("before_after", "What can start as soon as step 5 of the valve prv1 is done?",
     {"all": ["Pre-tighten bonnet", "Apply torque"], "none": ["Tighten lock nut", "Install diaphragm"]}),
    ("before_after", "Everything that has to be finished before op 110 on prv1, all the way back?",
     {"all": ["Insert valve stem", "Press-fit guide bushing", "Install stem O-ring"],
      "none": ["Tighten lock nut", "Install diaphragm", "Install seat O-ring", "Press-fit valve seat"]}),
    ("before_after", "prv1: what follows right after the stem assembly is installed?",
     {"all": ["Tighten lock nut"], "none": ["Install diaphragm", "Install spring assembly", "Apply torque"]}),
    ("before_after", "Which operations of prv1 depend on op 120, directly or further down the line?",
     {"all": ["Install diaphragm", "Install spring assembly", "Pre-tighten bonnet", "Apply torque"],
      "none": ["Install spring seat", "Press-fit valve seat", "Install seat O-ring"]}),
    ("before_after", "What is the immediate predecessor of press-fitting the valve seat on prv1?",
     {"all": ["Install seat O-ring"], "none": ["Install stem O-ring", "Press-fit guide bushing"]}),
    ("before_after", "prv1 step 3 - what has to happen directly before it?",
     {"all": ["Tighten lock nut"], "none": ["Install stem assembly", "Insert valve stem"]}),
    ("before_after", "In cm1, which operation comes straight after the locking plate goes in?",
     {"all": ["Install button"], "none": ["Install insulation plate", "Install screws"]}),
    ("before_after", "On cm15, what is done just before the plug TPA insulator is installed?",
     {"all": ["CCD inspection"], "none": ["Laser marking", "High-pressure air blow"]}),
    # ------------------------------------------------------------------ times (9)
    ("times", "How long is step 9 on the pressure reducing valve?", {"pattern": r"\b138\b"}),
    ("times", "cycle time of op 110, prv1", {"pattern": r"\b147\b"}),
    ("times", "How many seconds are planned for applying the torque on prv1?", {"pattern": r"\b78\b"}),
    ("times", "What's the time allowance for fitting the seat O-ring on prv1?", {"pattern": r"\b124\b"}),
    ("times", "Tightening the lock nut on prv1 - how long does that take?", {"pattern": r"\b58\b"}),
    ("times", "prv1 step 4 duration?", {"pattern": r"\b94\b"}),
    ("times", "What's the total assembly time for one prv1 valve, all operations added up?",
     {"pattern": r"\b1,?135\b"}),
    ("times", "Please give me the standard time for pressing in the guide bushing (prv1).",
     {"pattern": r"\b102\b"}),
    ("times", "How much time does pre-tightening the bonnet take on the reducing valve?", {"pattern": r"\b67\b"}),
    # ------------------------------------------------------------------ counts (7)
    ("counts", "How many operations does the prv1 routing have?",
     {"pattern": r"\b(12|twelve)\b.*(steps?|operations?|ops)\b"}),
    ("counts", "number of steps in cm16", {"pattern": r"\b(28|twenty-eight)\b.*(steps?|operations?)"}),
    ("counts", "How long is the cm19 process in steps?", {"pattern": r"\b(23|twenty-three)\b.*(steps?|operations?)"}),
    ("counts", "How many different part numbers make up the valve prv1?",
     {"pattern": r"\b(12|twelve)\b.*(parts?|part numbers|components)"}),
    ("counts", "How many distinct tools are used across the prv1 operations?",
     {"pattern": r"\b(4|four)\b.*tools?"}),
    ("counts", "How many connector products are documented?",
     {"pattern": r"\b(19|nineteen)\b.*(connectors?|products?)"}),
    ("counts", "cm18 - how many steps all together?", {"pattern": r"\b(22|twenty-two)\b.*(steps?|operations?)"}),
    # ------------------------------------------------------------------ products_using (8)
    ("products_using", "Which products are screwed together with an electric screwdriver?",
     only("cm1", "cm13", "cm14", among=ALL)),
    ("products_using", "Where is the hand press used? Which connectors?",
     only("cm9", "cm16", "cm18", "cm19", among=ALL)),
    ("products_using", "Which connectors need the automation equipment for press-fitting?",
     only("cm2", "cm3", among=ALL)),
    ("products_using", "Do any products get tested on a withstand voltage fixture? Which ones?",
     only("cm13", "cm14", among=ALL)),
    ("products_using", "Which products use part p44?", only("cm1", "cm2", "cm3", among=ALL)),
    ("products_using", "p84 screws - which connectors take them?", only("cm13", "cm14", among=ALL)),
    ("products_using", "What gets built with the p25 positioning springs?", only("cm10", "cm11", among=ALL)),
    ("products_using", "Is insulator core p54 used in more than one product? Which?", only("cm1", among=ALL)),
    # ------------------------------------------------------------------ loose_step (7)
    ("loose_step", "Where does the lock nut go on in the prv1 valve?", {"all": ["Tighten lock nut"]}),
    ("loose_step", "Which prv1 step handles the guide bushing?", {"all": ["Press-fit guide bushing"]}),
    ("loose_step", "At which operation is the diaphragm put in on prv1?", {"all": ["Install diaphragm"]}),
    ("loose_step", "cm15: where do the claws get fitted?", {"all": ["Install positioning claw"]}),
    ("loose_step", "Which step on cm14 dips the part in oil?", {"all": ["Immerse in electronic oil"]}),
    ("loose_step", "On cm1, when does the button go in?", {"all": ["Install button"]}),
    ("loose_step", "In cm19, at which step are the shrink tubes put on?", {"all": ["Apply heat shrink tube"]}),
    # ------------------------------------------------------------------ part_ref (6)
    ("part_ref", "What is p53 and in which operation is it fitted?",
     {"all": ["insulation button", "Install button"], "pattern": r"\bcm1\b"}),
    ("part_ref", "p85 - what is it, and where in the process is it used?",
     {"all": ["CCD inspection device", "CCD inspection"], "pattern": r"\bcm15\b"}),
    ("part_ref", "Tell me about part number p212: what it is, which product and which step.",
     {"all": ["lock nut", "Tighten lock nut"], "pattern": r"\bprv1\b"}),
    ("part_ref", "In which product and step is p72 installed?",
     {"all": ["guide pin", "Install guide pin"], "pattern": r"\bcm14\b"}),
    ("part_ref", "what's p28 and which operation uses it", {"all": ["positioning claw", "Install positioning claw"],
                                                         "pattern": r"\bcm15\b"}),
    ("part_ref", "Part p83: which product uses it and at which operation?",
     {"all": ["electronic oil", "Immerse in electronic oil"], "pattern": r"\bcm14\b"}),
    # ------------------------------------------------------------------ refuse (9)
    ("refuse", "What torque in Nm does the bonnet get tightened to on prv1?", {"refuse": True}),
    ("refuse", "What colour is the insulation button on cm1?", {"refuse": True}),
    ("refuse", "Who supplies the M4 composite slot screws for cm1?", {"refuse": True}),
    ("refuse", "What does one prv1 valve cost to assemble?", {"refuse": True}),
    ("refuse", "How many steps does connector cm25 have?", {"refuse": True}),
    ("refuse", "What happens at step 15 of the prv1 valve?", {"refuse": True}),
    ("refuse", "How many operators are staffed on the cm16 line per shift?", {"refuse": True}),
    ("refuse", "What material is the prv1 valve body made of?", {"refuse": True}),
    ("refuse", "Which grease do we put on the O-rings of prv1?", {"refuse": True}),
]


def main() -> None:
    out = Path(__file__).with_name("questions.jsonl")
    with open(out, "w", encoding="utf-8") as fh:
        for cat, q, exp in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")
    counts: dict[str, int] = {}
    for cat, _, _ in Q:
        counts[cat] = counts.get(cat, 0) + 1
    print(len(Q), counts)


if __name__ == "__main__":
    main()

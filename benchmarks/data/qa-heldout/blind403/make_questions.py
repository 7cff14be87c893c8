"""Write questions.jsonl of the blind403 held-out set (run from this folder). Expectations follow
the documents in docs/ as `kb show` prints them (times in seconds)."""

import json
from pathlib import Path


def both(*ids):
    """Pattern: every product ID named, whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "Which operation opens the GLC4 routing?", {"all": ["Load outer tube"]}),
    ("first_last", "what's the very last job on the gas lift cartridge before it's done", {"all": ["Stroke test"]}),
    ("first_last", "Where does FSB7 start - what's op one?", {"all": ["Load base star"]}),
    ("first_last", "Last thing that happens to the swivel base FSB7 before it leaves the line?", {"all": ["Load test"]}),
    ("first_last", "HGL9: first step?", {"all": ["Clamp column tube"]}),
    ("first_last", "How does the SRB2 bearing ring job finish up?", {"all": ["Rotation check"]}),
    # product_tools
    ("product_tools", "I need to stage tooling for GLC4. What tools does the whole routing call for?",
     {"all": ["tube fixture", "rod guide", "arbor press", "grease dispenser", "crimping press",
              "gas charging station", "force tester"]}),
    ("product_tools", "list every tool used building FSB7",
     {"all": ["base nest", "arbor press", "castor press", "torque driver", "base load tester"]}),
    ("product_tools", "Which tools show up in the HGL9 work instruction?",
     {"all": ["column fixture", "rod guide", "arbor press", "cover expander", "torque driver", "force tester"]}),
    ("product_tools", "What equipment do we need at the bench for the SRB2 bearing ring?",
     {"all": ["ring fixture", "grease dispenser", "cage gripper", "torque driver", "torque gauge"]}),
    ("product_tools", "what tool is used for step 3 on HGL9", {"all": ["arbor press"]}),
    # product_parts
    ("product_parts", "Give me the full parts list for GLC4.",
     {"ids": ["p12060", "p12061", "p12062", "p12063", "p12064", "p12065", "p12066"]}),
    ("product_parts", "which part numbers do I have to kit for one FSB7 base?",
     {"ids": ["p12067", "p12068", "p12069", "p12070", "p12072", "p12073"]}),
    ("product_parts", "What parts go into the heavy-duty lift column HGL9?",
     {"ids": ["p12075", "p12076", "p12063", "p12077", "p12078", "p12073"]}),
    ("product_parts", "SRB2 bill of materials please",
     {"ids": ["p12074", "p12065", "p12079", "p12071", "p12073"]}),
    # before_after
    ("before_after", "On GLC4, which steps feed directly into crimping the end cap?",
     {"all": ["Press rod seal", "Grease guide bushing"], "none": ["Charge nitrogen", "Stroke test"]}),
    ("before_after", "Once the nitrogen charge on GLC4 is done, what's the next operation?",
     {"all": ["Stroke test"], "none": ["Grease guide bushing", "Load outer tube"]}),
    ("before_after", "What does op 40 on FSB7 have to wait for?",
     {"all": ["Load base star"], "none": ["Press castor sockets", "Insert castors", "Load test"]}),
    ("before_after", "Everything that has to be finished, directly or indirectly, before the FSB7 load test can start?",
     {"all": ["Load base star", "Press castor sockets", "Insert castors", "Press taper bushing", "Screw hub cover"]}),
    ("before_after", "Which step is held up directly until the telescopic cover is on the HGL9 column?",
     {"all": ["Mount release lever"], "none": ["Insert gas cartridge", "Press rod seal", "Clamp column tube"]}),
    ("before_after", "For HGL9, which steps all have to be complete before the release lever gets mounted - "
     "not only the direct ones, the whole chain?",
     {"all": ["Clamp column tube", "Insert gas cartridge", "Press rod seal", "Fit telescopic cover"],
      "none": ["Release force test"]}),
    ("before_after", "On SRB2, what do we do right after the ball cage goes in?",
     {"all": ["Place upper race"], "none": ["Rotation check", "Place lower race"]}),
    # times
    ("times", "What's the total work content of GLC4 in seconds?", {"pattern": r"\b360\b|\b6 min"}),
    ("times", "How long is step 6 on GLC4?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "Sum of all op times for FSB7?", {"pattern": r"\b215\b"}),
    ("times", "how long does it take to pop the castors into the FSB7 base", {"pattern": r"\b40\b"}),
    ("times", "HGL9 - add up the step times for me, what's the total?", {"pattern": r"\b390\b|\b6\.5 min"}),
    ("times", "How much time is allowed for sliding the dust cover onto the HGL9 column?", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "On the gas lift cartridge, how many seconds for pressing the seal in?", {"pattern": r"\b35\b"}),
    # counts
    ("counts", "How many steps are in the GLC4 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many castors go on one FSB7?", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "How many different tools does HGL9 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "Number of screws in one SRB2 bearing ring?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "SRB2 has how many operations?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "How many distinct part numbers does the FSB7 swivel base use?", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "Which products go through the arbor press?",
     {"pattern": both("GLC4", "FSB7", "HGL9"), "none": ["SRB2"]}),
    ("products_using", "Where is the torque driver used - which products?",
     {"pattern": both("FSB7", "HGL9", "SRB2"), "none": ["GLC4"]}),
    ("products_using", "what products need the grease dispenser", {"pattern": both("GLC4", "SRB2"), "none": ["FSB7", "HGL9"]}),
    ("products_using", "Which of our products get tested on the force tester?",
     {"pattern": both("GLC4", "HGL9"), "none": ["FSB7", "SRB2"]}),
    ("products_using", "Which products use part p12073?", {"pattern": both("FSB7", "HGL9", "SRB2"), "none": ["GLC4"]}),
    ("products_using", "p12063 - which products is it in?", {"pattern": both("GLC4", "HGL9"), "none": ["FSB7", "SRB2"]}),
    # loose_step
    ("loose_step", "On GLC4, which step is the one where the nitrogen gets filled in?", {"all": ["Charge nitrogen"]}),
    ("loose_step", "FSB7 - which op puts the wheels on?", {"all": ["Insert castors"]}),
    ("loose_step", "On HGL9, the step where the dust boot is slid over the column: what tool does it use?",
     {"all": ["cover expander"]}),
    ("loose_step", "SRB2: which step puts the lube on the track?", {"all": ["Grease ball track"]}),
    ("loose_step", "GLC4, the one where the cap gets crimped onto the bottom of the tube - what tool is that?",
     {"all": ["crimping press"]}),
    ("loose_step", "On FSB7, when the cover gets screwed down onto the hub, how many screws go in?",
     {"pattern": r"\b3\b|\bthree\b"}),
    # part_ref
    ("part_ref", "What is p12063?", {"all": ["rod seal"]}),
    ("part_ref", "How many p12069 go into one FSB7?", {"pattern": r"\b5\b|\bfive\b"}),
    ("part_ref", "what's part p12076", {"all": ["gas cartridge"]}),
    ("part_ref", "Which step uses p12079?", {"all": ["Insert ball cage"]}),
    ("part_ref", "How many of p12073 does one SRB2 take?", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "What torque do the hub cover screws on FSB7 get tightened to?", {"refuse": True}),
    ("refuse", "What's the total cycle time for SRB2?", {"refuse": True}),
    ("refuse", "How long does the rotation check on SRB2 take?", {"refuse": True}),
    ("refuse", "What does the aluminium base star cost?", {"refuse": True}),
    ("refuse", "Who supplies the gas cartridge for HGL9?", {"refuse": True}),
    ("refuse", "How many operators run the GLC4 line?", {"refuse": True}),
    ("refuse", "What maximum load is the FSB7 base rated for?", {"refuse": True}),
    ("refuse", "What's the shelf life of the lithium grease?", {"refuse": True}),
]

if __name__ == "__main__":
    out = Path(__file__).resolve().parent / "questions.jsonl"
    with out.open("w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q), "questions")

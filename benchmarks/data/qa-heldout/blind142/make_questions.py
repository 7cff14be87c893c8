"""Write questions.jsonl of the blind142 held-out set (run from this folder).

Expectations follow docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def allof(*ids):
    """Whole-word pattern: every product named (lookaheads over the whole answer)."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


def only(names, others):
    return "(?s)^" + "".join(rf"(?!.*\b{o}\b)" for o in others) + "".join(rf"(?=.*\b{i}\b)" for i in names)


RHD4_TOOLS = ["head fixture", "gear tweezers", "grease gun", "spring hook", "arbor press", "torque driver", "test square"]
AWJ8_TOOLS = ["jaw fixture", "soft-face mallet", "worm tweezers", "arbor press", "spring hook", "grease gun", "jaw gauge"]
PLV2_TOOLS = ["pliers fixture", "arbor press", "grease gun", "spring hook", "torque driver", "test bar"]

Q = [
    # first_last
    ("first_last", "first op on the RHD4 ratchet head?", {"all": ["Clamp head body"]}),
    ("first_last", "what's the last thing done on awj8 before it leaves the bench", {"all": ["Jaw travel check"]}),
    ("first_last", "PLV2 - which operation closes out the job?", {"all": ["Locking test"]}),
    ("first_last", "where does the wrench jaw build start, what op", {"all": ["Clamp wrench body"]}),
    ("first_last", "final op for rhd4", {"all": ["Ratchet function test"]}),
    ("first_last", "Pliers pivot PLV2: what do you do first?", {"all": ["Clamp fixed handle"]}),
    # product_tools
    ("product_tools", "list every tool the RHD4 routing needs", {"all": RHD4_TOOLS}),
    ("product_tools", "tools for AWJ8?", {"all": AWJ8_TOOLS}),
    ("product_tools", "what tooling does the PLV2 pivot assembly call for", {"all": PLV2_TOOLS}),
    ("product_tools", "is a torque driver needed anywhere on the AWJ8 jaw?", {"yes": False}),
    ("product_tools", "does the ratchet head RHD4 go through the arbor press at some point?", {"yes": True}),
    # product_parts
    ("product_parts", "full parts list for RHD4 pls", {"ids": [f"p{n}" for n in range(4950, 4958)]}),
    ("product_parts", "which part numbers go into the adjustable wrench jaw AWJ8", {"ids": ["p4960", "p4961", "p4962", "p4963", "p4964", "p4952"]}),
    ("product_parts", "PLV2 BOM?", {"ids": [f"p{n}" for n in range(4970, 4977)] + ["p4952"]}),
    ("product_parts", "what parts get consumed at step 7 of PLV2", {"ids": ["p4975", "p4976"]}),
    # before_after
    ("before_after", "RHD4: which ops feed straight into Fit cover plate?", {"all": ["Grease gear", "Install reversing lever"], "none": ["Ratchet function test", "Fit pawl"]}),
    ("before_after", "rhd4 - does the pawl have to be in before the reversing lever goes on?", {"yes": True}),
    ("before_after", "on AWJ8 must the detent spring be fitted before the worm pin gets pressed?", {"yes": False}),
    ("before_after", "AWJ8, what comes right after press worm pin", {"all": ["Grease jaw slide"], "none": ["Jaw travel check"]}),
    ("before_after", "PLV2 what's the op immediately ahead of the locking test", {"all": ["Mount release lever"], "none": ["Hook release spring", "Insert adjusting screw"]}),
    ("before_after", "On the ratchet head, everything that depends on the gear wheel being in, directly or further down the line?", {"all": ["Grease gear", "Fit cover plate", "Ratchet function test"], "none": ["Fit pawl", "Install reversing lever", "Clamp head body"]}),
    ("before_after", "PLV2: all the work that has to be done before the adjusting screw can go in", {"all": ["Clamp fixed handle", "Position upper jaw", "Press pivot rivet", "Lubricate pivot", "Hook release spring"], "none": ["Mount release lever", "Locking test"]}),
    # times
    ("times", "std time for step 4 on RHD4?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "how long does the ratchet function test take", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "total std time for one RHD4", {"pattern": r"\b350\b|\b5 ?min\w* (and )?50"}),
    ("times", "AWJ8 total time, all ops", {"pattern": r"\b225\b|\b3\.75 ?min"}),
    ("times", "how long to press the worm pin on the wrench jaw?", {"pattern": r"\b40\b"}),
    ("times", "time for op 3 awj8", {"pattern": r"\b45\b"}),
    ("times", "cycle time on the greasing of the RHD4 gear?", {"pattern": r"\b25\b"}),
    # counts
    ("counts", "how many ops on PLV2", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of steps in the AWJ8 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different tools does the RHD4 use", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count of distinct tools on PLV2?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many part numbers are on the AWJ8 list", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many lever rivets go into one PLV2", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products go through the arbor press?", {"pattern": allof("RHD4", "AWJ8", "PLV2")}),
    ("products_using", "where's the torque driver used - which products", {"pattern": only(["RHD4", "PLV2"], ["AWJ8"])}),
    ("products_using", "which assemblies take the grease dose p4952?", {"pattern": allof("RHD4", "AWJ8", "PLV2")}),
    ("products_using", "who needs a spring hook", {"pattern": allof("RHD4", "AWJ8", "PLV2")}),
    ("products_using", "which product is the soft-face mallet for", {"pattern": only(["AWJ8"], ["RHD4", "PLV2"])}),
    ("products_using", "what products use the test square", {"pattern": only(["RHD4"], ["AWJ8", "PLV2"])}),
    # loose_step
    ("loose_step", "on the RHD4, what tool do you use when the pawl and its little spring go in", {"all": ["spring hook"]}),
    ("loose_step", "AWJ8: what part goes in when the jaw gets slid into the slot?", {"ids": ["p4961"]}),
    ("loose_step", "PLV2 what's the fixture for lining up the upper jaw", {"all": ["pliers fixture"]}),
    ("loose_step", "RHD4, the bit where the lever is pushed through the head - how long is it?", {"pattern": r"\b40\b"}),
    ("loose_step", "AWJ8 which step number is the one where the worm gets pinned", {"pattern": r"\b4\b"}),
    ("loose_step", "pliers: what tool when the adjuster screw is run into the handle end?", {"all": ["torque driver"]}),
    # part_ref
    ("part_ref", "what is p4957 for?", {"pattern": r"cover screw|Fit cover plate"}),
    ("part_ref", "qty of p4976 per pliers?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step uses p4963", {"all": ["Press worm pin"]}),
    ("part_ref", "p4954 - what is it", {"all": ["pawl spring"]}),
    ("part_ref", "p4972 goes in at which op, and with what tool?", {"all": ["Press pivot rivet", "arbor press"]}),
    # refuse
    ("refuse", "std time for the PLV2 locking test?", {"refuse": True}),
    ("refuse", "total cycle time for a PLV2 pivot", {"refuse": True}),
    ("refuse", "what torque do the RHD4 cover screws get tightened to?", {"refuse": True}),
    ("refuse", "who supplies the gear wheels for the ratchet head?", {"refuse": True}),
    ("refuse", "which grease grade is specified for the AWJ8 jaw slide", {"refuse": True}),
    ("refuse", "what station does the AWJ8 jaw travel check run on?", {"refuse": True}),
    ("refuse", "first op on the TCT9 tube cutter?", {"refuse": True}),
    ("refuse", "what drawing revision is the AWJ8 instruction at", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))

"""Write questions.jsonl of the blind156 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

BTF4_TOOLS = ["faucet fixture", "assembly pliers", "washer tweezers", "torque wrench", "seal press", "pressure test bench"]
KCP2_TOOLS = ["coupler nest", "assembly pliers", "spring hook", "seal press", "torque wrench", "relief valve key",
              "label printer", "pressure test bench"]
SYP6_TOOLS = ["pump fixture", "assembly pliers", "seal press", "torque wrench", "fitting wrench", "flow test rig"]
BTF4_PARTS = ["p9301", "p9302", "p9300", "p9304", "p9305", "p9306", "p9307", "p9308"]
KCP2_PARTS = ["p9311", "p9312", "p9300", "p9313", "p9314", "p9315", "p9316", "p9317", "p9318"]
SYP6_PARTS = ["p9321", "p9322", "p9323", "p9324", "p9316", "p9325", "p9326"]

Q = [
    # first_last
    ("first_last", "BTF4.first_step", {"all": ["Clamp faucet body"]}),
    ("first_last", "last op on btf4?", {"all": ["Leak test"]}),
    ("first_last", "operation at min(step) where product = KCP2", {"all": ["Load coupler body"]}),
    ("first_last", "What's the final thing done on the keg coupler before it ships?", {"all": ["Pressure test"]}),
    ("first_last", "syrup pump SYP6 - which step opens the sequence", {"all": ["Mount pump housing"]}),
    ("first_last", "SYP6 last_step", {"all": ["Prime test"]}),
    # product_tools
    ("product_tools", "list distinct tools for BTF4", {"all": BTF4_TOOLS}),
    ("product_tools", "SELECT DISTINCT tool FROM steps WHERE product = 'KCP2'", {"all": KCP2_TOOLS}),
    ("product_tools", "Which tools do I need on the bench to build the syrup pump?", {"all": SYP6_TOOLS}),
    ("product_tools", "tool for SYP6 step 6", {"all": ["fitting wrench"]}),
    ("product_tools", "btf4 step 3 -> tool?", {"all": ["washer tweezers"]}),
    # product_parts
    ("product_parts", "list part ids for BTF4", {"ids": BTF4_PARTS}),
    ("product_parts", "parts(KCP2)", {"ids": KCP2_PARTS}),
    ("product_parts", "What parts go into the SYP6 syrup pump?", {"ids": SYP6_PARTS}),
    ("product_parts", "part numbers consumed at KCP2 op 50", {"ids": ["p9315", "p9316"]}),
    # before_after
    ("before_after", "BTF4: direct predecessors of step 6 (mount faucet shank)",
     {"all": ["Screw lever collar", "Press seat washer"], "none": ["Leak test"]}),
    ("before_after", "predecessors(BTF4, 'Press seat washer')",
     {"all": ["Clamp faucet body"], "none": ["Insert lever shaft", "Fit ball washer", "Screw lever collar"]}),
    ("before_after", "Everything that has to be done on the BTF4 before the leak test, all the way back to the start",
     {"all": ["Clamp faucet body", "Insert lever shaft", "Fit ball washer", "Screw lever collar", "Press seat washer",
              "Mount faucet shank"]}),
    ("before_after", "KCP2: which ops come directly after op 10?",
     {"all": ["Insert probe", "Press check valve"], "none": ["Fit probe spring", "Mount handle"]}),
    ("before_after", "On the keg coupler, does the check valve pressing have to wait for the probe spring?",
     {"yes": False}),
    ("before_after", "KCP2 Mount handle depends_on = ?",
     {"all": ["Fit probe spring", "Press check valve"], "none": ["Pressure test", "Apply rating label"]}),
    ("before_after", "SYP6: what is the step immediately after attaching the gas motor",
     {"all": ["Fit barb fittings"], "none": ["Mount valve plate"]}),
    # times
    ("times", "sum(time) for BTF4", {"pattern": r"\b350\b"}),
    ("times", "total cycle time of KCP2 in seconds", {"pattern": r"\b235\b"}),
    ("times", "BTF4 step 4 duration", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "how long does the leak test take on the btf4", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "time(KCP2, op 30)", {"pattern": r"\b25\b"}),
    ("times", "keg coupler: how long is the check valve press-in?", {"pattern": r"\b30\b"}),
    ("times", "seconds needed to put the lever shaft into the BTF4 body", {"pattern": r"\b45\b"}),
    # counts
    ("counts", "count steps where product = BTF4", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count(steps) KCP2", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools does the syrup pump use", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "COUNT(DISTINCT tool) for KCP2", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many hex screws go into one SYP6?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "number of O-rings fitted on a KCP2", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using
    ("products_using", "which products use the torque wrench", {"all": ["BTF4", "KCP2", "SYP6"]}),
    ("products_using", "products where tool = 'pressure test bench'", {"all": ["BTF4", "KCP2"], "none": ["SYP6"]}),
    ("products_using", "Which products is the EPDM O-ring used in?", {"all": ["BTF4", "KCP2"], "none": ["SYP6"]}),
    ("products_using", "products containing p9316", {"all": ["KCP2", "SYP6"], "none": ["BTF4"]}),
    ("products_using", "where does the seal press get used - which products?", {"all": ["BTF4", "KCP2", "SYP6"]}),
    ("products_using", "Which products need a label printer?", {"all": ["KCP2"], "none": ["BTF4", "SYP6"]}),
    # loose_step
    ("loose_step", "BTF4, the bit where the washer gets pushed into the spout - which operation is that?",
     {"all": ["Press seat washer"]}),
    ("loose_step", "keg coupler: the step where the spring goes over the probe, what tool is used there?",
     {"all": ["spring hook"]}),
    ("loose_step", "on KCP2 when does the sticker go on? op name please", {"all": ["Apply rating label"]}),
    ("loose_step", "SYP6: which step is it where the motor gets bolted on?", {"all": ["Attach gas motor"]}),
    ("loose_step", "syrup pump - the hose connectors being screwed into the ports, which step number is that",
     {"pattern": r"\b6\b"}),
    ("loose_step", "btf4: time for tightening the collar onto the body", {"pattern": r"\b60\b|\b1 min"}),
    # part_ref
    ("part_ref", "what is p9317 for", {"all": ["relief valve"]}),
    ("part_ref", "qty of p9323 in SYP6", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p9306?", {"all": ["seat washer"]}),
    ("part_ref", "Where does p9314 get fitted (product and step)?", {"all": ["KCP2", "Press check valve"]}),
    ("part_ref", "how many of part p9316 per KCP2", {"pattern": r"\b2\b|\btwo\b"}),
    # refuse
    ("refuse", "sum(time) for SYP6", {"refuse": True}),
    ("refuse", "How long does the prime test take on the syrup pump?", {"refuse": True}),
    ("refuse", "torque value for the BTF4 lever collar", {"refuse": True}),
    ("refuse", "Which workstation runs op 50 of the KCP2?", {"refuse": True}),
    ("refuse", "unit cost of the keg coupler check valve", {"refuse": True}),
    ("refuse", "who supplies the EPDM O-rings?", {"refuse": True}),
    ("refuse", "what air pressure is the BTF4 leak test run at", {"refuse": True}),
    ("refuse", "count steps where product = CRG1", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))

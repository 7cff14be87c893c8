"""Write questions.jsonl of the blind190 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def w(p):
    return rf"\b{p}\b"


SKG4_TOOLS = ["soldering jig", "soldering torch", "pickling bath", "wire bending pliers", "glue applicator", "buffing wheel"]
CRK8_TOOLS = ["key vise", "glue applicator", "pad iron", "spring hook", "screwdriver", "leak light"]
FHC2_TOOLS = ["collet chuck", "cork pusher", "screwdriver", "crown wrench", "cleaning rod gauge", "leak light"]
OOK3_TOOLS = ["key vise", "soldering torch", "glue applicator", "spring hook", "screwdriver", "feeler gauge"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building the SKG4 key guard?", {"all": ["Clamp guard body"]}),
    ("first_last", "Which operation closes out the clarinet register key CRK8?", {"all": ["Leak test"]}),
    ("first_last", "On FHC2, what do you start with?", {"all": ["Clamp head joint"]}),
    ("first_last", "Last job on the oboe octave key OOK3 before it's finished?", {"all": ["Regulate venting"]}),
    ("first_last", "How does the SKG4 routing end - what's the final op?", {"all": ["Polish guard"]}),
    ("first_last", "first op on register key crk8?", {"all": ["Hold register key"]}),
    # product_tools
    ("product_tools", "List every tool I need for the SKG4 saxophone key guard.", {"all": SKG4_TOOLS}),
    ("product_tools", "What tools go into assembling the clarinet register key CRK8?", {"all": CRK8_TOOLS}),
    ("product_tools", "Tooling for the FHC2 flute crown, all of it please", {"all": FHC2_TOOLS}),
    ("product_tools", "Which tools are used across the whole OOK3 octave key job?", {"all": OOK3_TOOLS}),
    ("product_tools", "What equipment do I have to lay out on the bench to build SKG4?", {"all": SKG4_TOOLS}),
    # product_parts
    ("product_parts", "Give me the full parts list for SKG4.", {"ids": ["p7080", "p7081", "p7082", "p7083", "p7084"]}),
    ("product_parts", "Which parts does the CRK8 register key consist of?", {"ids": ["p7086", "p7087", "p7088", "p7090"]}),
    ("product_parts", "What components go into the flute head joint crown FHC2?", {"ids": ["p7092", "p7093", "p7094", "p7095", "p7096", "p7097"]}),
    ("product_parts", "All the part numbers I need to pull for one OOK3", {"ids": ["p7082", "p7085", "p7089", "p7090", "p7098", "p7099"]}),
    # before_after
    ("before_after", "On SKG4, what has to be done immediately before the felt bumpers go in?",
     {"all": ["Pickle joints", "Bend guard wire"], "none": ["Polish guard"]}),
    ("before_after", "Do the joints on SKG4 have to be pickled before the guard is polished?", {"yes": True}),
    ("before_after", "What comes right after seating the pad on CRK8?",
     {"all": ["Mount key on posts"], "none": ["Leak test", "Adjust spring tension"]}),
    ("before_after", "Everything that must be finished before the register key is mounted on its posts (CRK8)?",
     {"all": ["Hold register key", "Glue key pad", "Seat pad", "Fit needle spring"], "none": ["Adjust spring tension", "Leak test"]}),
    ("before_after", "Can I put the flat spring on the OOK3 before the key cup is soldered?", {"yes": False}),
    ("before_after", "What directly follows clamping the key arm on OOK3?",
     {"all": ["Solder key cup", "Glue cork bumper"], "none": ["Mount key", "Regulate venting"]}),
    ("before_after", "Which FHC2 steps come after the crown cap is screwed on?",
     {"all": ["Set cork position", "Leak test"], "none": ["Insert head cork", "Fit crown screw", "Clamp head joint"]}),
    # times
    ("times", "How long does soldering the guard feet take on SKG4?", {"pattern": r"\b180\b|\b3 min"}),
    ("times", "Total work content for one SKG4 key guard?", {"pattern": w(555)}),
    ("times", "Time allowed for op 30 on CRK8?", {"pattern": r"\b60\b|\b1 min"}),
    ("times", "What's the total assembly time for the clarinet register key CRK8?", {"pattern": w(255)}),
    ("times", "How many seconds does step 4 of OOK3 take?", {"pattern": w(90)}),
    ("times", "Adding it all up, how long does an OOK3 octave key take?", {"pattern": r"\b390\b|\b6\.5 min"}),
    ("times", "how long to bend the guard wire on skg4", {"pattern": w(75)}),
    # counts
    ("counts", "How many steps are in the SKG4 routing?", {"pattern": w(6)}),
    ("counts", "Number of operations on the CRK8 sheet?", {"pattern": w(7)}),
    ("counts", "How many different tools does FHC2 need?", {"pattern": w(6)}),
    ("counts", "How many distinct part numbers go into OOK3?", {"pattern": w(6)}),
    ("counts", "How many guard feet get soldered onto the SKG4 guard?", {"pattern": w(3)}),
    ("counts", "How many different tools are used on the CRK8 register key?", {"pattern": w(6)}),
    # products_using
    ("products_using", "Which products use the glue applicator?",
     {"pattern": r"(?=[\s\S]*\bskg4\b)(?=[\s\S]*\bcrk8\b)(?=[\s\S]*\book3\b)", "none": ["fhc2"]}),
    ("products_using", "Where is the leak light used?",
     {"pattern": r"(?=[\s\S]*\bcrk8\b)(?=[\s\S]*\bfhc2\b)", "none": ["skg4", "ook3"]}),
    ("products_using", "What do we build with the soldering torch?",
     {"pattern": r"(?=[\s\S]*\bskg4\b)(?=[\s\S]*\book3\b)", "none": ["crk8", "fhc2"]}),
    ("products_using", "Which assemblies need a screwdriver?",
     {"pattern": r"(?=[\s\S]*\bcrk8\b)(?=[\s\S]*\bfhc2\b)(?=[\s\S]*\book3\b)", "none": ["skg4"]}),
    ("products_using", "Which products is the silver solder rod p7082 used in?",
     {"pattern": r"(?=[\s\S]*\bskg4\b)(?=[\s\S]*\book3\b)", "none": ["crk8", "fhc2"]}),
    ("products_using", "Is the pivot screw p7090 shared - which products take it?",
     {"pattern": r"(?=[\s\S]*\bcrk8\b)(?=[\s\S]*\book3\b)", "none": ["skg4", "fhc2"]}),
    # loose_step
    ("loose_step", "Which CRK8 step is the one where the pad gets pressed flat?", {"all": ["Seat pad"]}),
    ("loose_step", "On SKG4, which step is the acid bath one?", {"all": ["Pickle joints"]}),
    ("loose_step", "At which FHC2 step do the felt washers go on?", {"all": ["Screw on crown"]}),
    ("loose_step", "Which OOK3 operation is the one where the spring gets riveted on?", {"all": ["Install flat spring"]}),
    ("loose_step", "What tool do I drive the pivot screw on CRK8 with?", {"all": ["screwdriver"]}),
    ("loose_step", "Which step on the SKG4 gives it the mirror shine?", {"all": ["Polish guard"]}),
    # part_ref
    ("part_ref", "What is p7087 for?", {"all": ["leather pad"]}),
    ("part_ref", "How many of p7097 go into one FHC2?", {"pattern": w(2)}),
    ("part_ref", "What's part p7083?", {"all": ["guard wire"]}),
    ("part_ref", "How many p7090 does the oboe octave key OOK3 take?", {"pattern": w(2)}),
    ("part_ref", "Which step uses p7094?", {"all": ["Insert head cork"]}),
    # refuse
    ("refuse", "What torque goes on the pivot screw of CRK8?", {"refuse": True}),
    ("refuse", "How long does it take to screw the crown cap down on FHC2?", {"refuse": True}),
    ("refuse", "What diameter is the leather pad on the CRK8, in mm?", {"refuse": True}),
    ("refuse", "Who supplies the silver solder rod?", {"refuse": True}),
    ("refuse", "What temperature should the soldering torch run at for SKG4?", {"refuse": True}),
    ("refuse", "What's the assembly sequence for the bassoon whisper key?", {"refuse": True}),
    ("refuse", "Which acid is in the pickling bath?", {"refuse": True}),
    ("refuse", "How many OOK3 octave keys do we build per shift?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")

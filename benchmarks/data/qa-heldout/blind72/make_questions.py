"""Write questions.jsonl of the blind72 held-out set (run from this folder).

Every expectation follows docs/ as `kb show <ID> --json` prints it (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def every(*ids: str) -> str:
    """A pattern that needs every product ID as a whole word, anywhere in the answer."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


MTD4_TOOLS = ["assembly fixture", "plunger press", "micro tweezers", "torque driver", "latch press",
              "snap fixture", "label printer", "force gauge"]
CLU8_TOOLS = ["assembly fixture", "battery press", "soldering iron", "ESD tweezers", "guide press",
              "torque driver", "snap fixture", "radiometer"]
ITH2_TOOLS = ["assembly fixture", "bushing press", "micro tweezers", "torque driver", "hex key",
              "press roller", "go/no-go gauge"]
MTD4_PARTS = [f"p69{n:02d}" for n in range(1, 10)]
CLU8_PARTS = [f"p69{n}" for n in range(21, 29)] + ["p6905"]
ITH2_PARTS = [f"p69{n}" for n in range(41, 48)] + ["p6905"]

Q = [
    # first_last
    ("first_last", "Could you tell me which operation starts the assembly of the mixing tip dispenser MTD4?",
     {"all": ["Mount dispenser housing"]}),
    ("first_last", "Kindly confirm the final operation performed on MTD4.", {"all": ["Stroke test"]}),
    ("first_last", "What is the very first thing done when building the curing light CLU8?",
     {"all": ["Seat handle shell"]}),
    ("first_last", "Which operation closes out the CLU8 routing?", {"all": ["Irradiance test"]}),
    ("first_last", "With which operation does the impression tray holder ITH2 begin?",
     {"all": ["Clamp base plate"]}),
    ("first_last", "What is the last step in the ITH2 assembly process, please?", {"all": ["Function check"]}),
    # product_tools
    ("product_tools", "Please list every tool needed to assemble MTD4.", {"all": MTD4_TOOLS}),
    ("product_tools", "Which tools does the CLU8 curing light require across its whole routing?",
     {"all": CLU8_TOOLS}),
    ("product_tools", "What tooling should be staged at the bench before we build the impression tray holder ITH2?",
     {"all": ITH2_TOOLS}),
    ("product_tools", "Is a soldering iron needed anywhere in the ITH2 process?", {"yes": False}),
    ("product_tools", "Kindly confirm that the mixing tip dispenser calls for a torque driver at some step.",
     {"yes": True}),
    # product_parts
    ("product_parts", "Please list all part numbers that go into MTD4.", {"ids": MTD4_PARTS}),
    ("product_parts", "Which parts are consumed when building one CLU8?", {"ids": CLU8_PARTS}),
    ("product_parts", "Kindly give me the complete parts list for the impression tray holder ITH2.",
     {"ids": ITH2_PARTS}),
    ("product_parts", "What parts are fitted in step 4 of MTD4?", {"ids": ["p6906", "p6905"]}),
    # before_after
    ("before_after", "Which operations must be completed immediately before Snap side cover on MTD4?",
     {"all": ["Mount trigger lever", "Press cartridge latch"], "none": ["Fit ratchet pawl", "Insert plunger rods"]}),
    ("before_after", "What follows directly after step 1 of the MTD4 dispenser?",
     {"all": ["Insert plunger rods", "Press cartridge latch"], "none": ["Fit ratchet pawl", "Snap side cover"]}),
    ("before_after", "Kindly list every operation that has to be finished before Close housing can start on CLU8.",
     {"all": ["Seat handle shell", "Insert battery pack", "Solder charge contacts", "Mount LED board",
              "Fit light guide"], "none": ["Attach light shield", "Irradiance test"]}),
    ("before_after", "On CLU8, what comes right after the LED board has been mounted?",
     {"all": ["Fit light guide"], "none": ["Close housing", "Solder charge contacts"]}),
    ("before_after", "Does pressing the cartridge latch on MTD4 have to wait until the ratchet pawl is fitted?",
     {"yes": False}),
    ("before_after", "In the ITH2 instruction, which step is carried out immediately after Fit tray clamp?",
     {"all": ["Mount knurled knob"], "none": ["Attach rubber feet", "Insert slide rails"]}),
    ("before_after", "Once the battery pack is in the CLU8 handle, which operations still depend on it, all the way to the end?",
     {"all": ["Solder charge contacts", "Close housing", "Attach light shield", "Irradiance test"],
      "none": ["Mount LED board", "Fit light guide", "Seat handle shell"]}),
    # times
    ("times", "How long does step 2 of MTD4 take?", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "What is the total assembly time for the mixing tip dispenser MTD4?", {"pattern": r"\b400\b"}),
    ("times", "Please state the time allotted to the stroke test on MTD4.", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "How much time is planned for soldering the charge contacts on CLU8?", {"pattern": r"\b90\b"}),
    ("times", "What is the overall work content of one CLU8 curing light?", {"pattern": r"\b405\b"}),
    ("times", "How long does op 50 of CLU8 take?", {"pattern": r"\b40\b"}),
    ("times", "Kindly confirm the duration of the cartridge latch pressing on the dispenser MTD4.",
     {"pattern": r"\b45\b"}),
    # counts
    ("counts", "How many steps does the MTD4 routing have?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many operations make up the ITH2 assembly?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many distinct tools are used for CLU8?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different part numbers does the impression tray holder need?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many M2 screws are driven in when the CLU8 housing is closed?", {"pattern": r"\b4\b|\bfour\b"}),
    ("counts", "Could you tell me how many different tools the ITH2 process uses?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "Which products use the torque driver?", {"pattern": every("MTD4", "CLU8", "ITH2")}),
    ("products_using", "Please list the products that need the snap fixture.",
     {"pattern": every("MTD4", "CLU8"), "none": ["ITH2"]}),
    ("products_using", "In which products are the micro tweezers used?",
     {"pattern": every("MTD4", "ITH2"), "none": ["CLU8"]}),
    ("products_using", "Which assemblies take part p6905?", {"pattern": every("MTD4", "CLU8", "ITH2")}),
    ("products_using", "Which of our products call for an assembly fixture?",
     {"pattern": every("MTD4", "CLU8", "ITH2")}),
    ("products_using", "Is the soldering iron used in any product, and if so which?",
     {"pattern": every("CLU8"), "none": ["MTD4", "ITH2"]}),
    # loose_step
    ("loose_step", "On MTD4, what tool is used for the bit where the latch gets pushed into the front of the barrel?",
     {"all": ["latch press"]}),
    ("loose_step", "For CLU8, which parts go in when the light guide is pushed into the nose?",
     {"ids": ["p6925", "p6926"]}),
    ("loose_step", "In ITH2, what tool do we use when the feet are stuck on underneath?", {"all": ["press roller"]}),
    ("loose_step", "What instrument is used to measure the light output of the curing light at the end?",
     {"all": ["radiometer"]}),
    ("loose_step", "On the dispenser, what parts are needed where the pawl and its little spring are put on?",
     {"ids": ["p6903", "p6904"]}),
    ("loose_step", "Which tool is used on ITH2 when the knob and its spring are threaded onto the spindle?",
     {"all": ["hex key"]}),
    # part_ref
    ("part_ref", "What is part p6907 used for?", {"all": ["latch"]}),
    ("part_ref", "How many of part p6947 are required for one ITH2?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which product and operation is p6924 installed?", {"all": ["CLU8", "Mount LED board"]}),
    ("part_ref", "How many p6902 does one MTD4 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "Kindly tell me what p6942 is.", {"all": ["guide bushing"]}),
    # refuse
    ("refuse", "What torque setting is specified for the torque driver on MTD4?", {"refuse": True}),
    ("refuse", "Who supplies the Li-ion battery pack used in the CLU8 curing light?", {"refuse": True}),
    ("refuse", "How long does the function check on the impression tray holder take?", {"refuse": True}),
    ("refuse", "What wavelength should the curing light emit during the irradiance test?", {"refuse": True}),
    ("refuse", "What is the unit cost of the mixing tip dispenser?", {"refuse": True}),
    ("refuse", "Which operator is certified for the soldering work on CLU8?", {"refuse": True}),
    ("refuse", "How many mixing tips are packed with each MTD4 dispenser?", {"refuse": True}),
    ("refuse", "What is the cycle time of the amalgam mixer AMX3 line?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))

"""Write questions.jsonl of the blind100 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID> --json` prints them (times in seconds).
Products are matched as whole words, by ID or kind; refusal questions hold no part ID.
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*names):
    """A whole-word lookahead for each product (ID or kind)."""
    return "(?s)" + "".join(rf"(?=.*\b({n})\b)" for n in names)


BTC8 = r"BTC8|battery terminal clamp"
MIV2 = r"MIV2|microinverter"
PWO4 = r"PWO4|power optimizer"
SCC6 = r"SCC6|solar charge controller"

Q = [
    # first_last
    ("first_last", "Hi Jana, we're putting the BTC8 battery clamps on a new bench next week and I'm writing the "
     "operator card. What's the very last thing they do before a clamp goes in the box?", {"all": ["Pull test"]}),
    ("first_last", "Hello, I need to fill in the traveller for the microinverter MIV2. Which operation opens the "
     "routing?", {"all": ["Load enclosure"]}),
    ("first_last", "Morning! Quick one on MIV2 again: the shipping team asks what the final operation is on that "
     "unit so they know when it's released to them.", {"all": ["Burn-in test"]}),
    ("first_last", "Hi, new starter on the optimizer cell today. For PWO4, what does he do first when a fresh "
     "housing arrives?", {"all": ["Load housing"]}),
    ("first_last", "Dear Tom, for the PWO4 power optimizer, how does the process finish, i.e. which step is the "
     "closing one?", {"all": ["Insulation test"]}),
    ("first_last", "Hi all, the charge controller line starts up on Monday. Where does the SCC6 build begin, what "
     "is operation one?", {"all": ["Mount heatsink"]}),

    # product_tools
    ("product_tools", "Hi, tooling audit this week. Can you give me the full list of tools the BTC8 terminal clamp "
     "routing calls for, across all of its steps?",
     {"all": ["clamp fixture", "hex key", "nut driver", "hydraulic crimper", "heat gun", "torque wrench",
              "cover press", "pull tester"]}),
    ("product_tools", "Hello Marek, we're moving the microinverter line to hall 2. Which tools have to travel with "
     "it? I need everything MIV2 uses.",
     {"all": ["potting nest", "pad applicator", "torque driver", "gland spanner", "soldering station", "tie gun",
              "potting dispenser", "burn-in rack"]}),
    ("product_tools", "Good afternoon. Purchasing wants to duplicate the power optimizer station. What tools does "
     "PWO4 need in total?",
     {"all": ["assembly nest", "board press", "MC4 assembly tool", "heat gun", "adhesive dispenser", "tie gun",
              "insulation tester"]}),
    ("product_tools", "Hi, the SCC6 work instruction is a PDF and I can't copy from it on my phone. Which tools do "
     "I need to lay out for a complete charge controller build?",
     {"all": ["torque wrench", "ESD tweezers", "insertion press", "fuse puller", "torque driver", "cover press",
              "PV simulator"]}),
    ("product_tools", "Hello, on the power optimizer the lid gets glued on near the end. What tool is used for "
     "that?", {"all": ["adhesive dispenser"]}),

    # product_parts
    ("product_parts", "Hi Eva, stores want to kit the BTC8 clamp. Could you list every part number that goes into "
     "one?", {"ids": ["p8701", "p8702", "p8703", "p8704", "p8705", "p8706", "p8707", "p8708", "p8709"]}),
    ("product_parts", "Hello, for the MIV2 bill of materials check: which parts (with numbers) does the routing "
     "consume?", {"ids": ["p8720", "p8721", "p8722", "p8723", "p8724", "p8725", "p8726", "p8727", "p8728",
                          "p8729", "p8730"]}),
    ("product_parts", "Hi, I'm setting up kanban bins for the power optimizer. What parts does PWO4 use?",
     {"ids": ["p8760", "p8761", "p8762", "p8763", "p8764", "p8765", "p8766", "p8727"]}),
    ("product_parts", "Morning. The SCC6 kit came up short last shift. Which part numbers should be in the kit for "
     "one solar charge controller?", {"ids": ["p8740", "p8741", "p8742", "p8743", "p8744", "p8745", "p8746",
                                              "p8747", "p8748", "p8730", "p8708"]}),

    # before_after
    ("before_after", "Hi, on the BTC8 clamp the lug gets bolted to the clamp tab in step 6. Which steps feed "
     "directly into that one?",
     {"all": ["Start clamp nut", "Shrink sleeve"], "none": ["Fit insulating cover", "Pull test"]}),
    ("before_after", "Hello, a question about the heat-shrink on BTC8. Before the sleeve can be shrunk, what has "
     "to be done already, all the way back to the start?",
     {"all": ["Crimp cable lug", "Load clamp body"],
      "none": ["Insert clamp bolt", "Start clamp nut", "Bolt lug to clamp"]}),
    ("before_after", "Hi Petra, soldering on MIV2 keeps waiting for material. What are the operations that must be "
     "finished right before the terminals are soldered?",
     {"all": ["Mount power board", "Fit DC input leads"], "none": ["Dress cables", "Pot electronics"]}),
    ("before_after", "Hello, to balance the MIV2 line better I'd like to start the DC input leads early. Is it "
     "allowed to fit the DC leads before the thermal pad has been laid?", {"yes": True}),
    ("before_after", "Hi, on SCC6 the display connection is done at a side table. What has to be finished "
     "immediately before it?",
     {"all": ["Fit control board"], "none": ["Insert fuse holder", "Fit battery fuse"]}),
    ("before_after", "Hi team, on the charge controller: once the fuse holder has been pressed in, which steps "
     "follow from it, directly or later, until the end of the build?",
     {"all": ["Fit battery fuse", "Screw terminal block", "Snap front cover", "Charge test"],
      "none": ["Connect display", "Fit control board", "Mount heatsink"]}),
    ("before_after", "Hello, the PWO4 operator finished sealing the cable entries. What's the next operation after "
     "that?", {"all": ["Bond lid"], "none": ["Secure leads", "Insulation test"]}),

    # times
    ("times", "Hi, I'm checking the crimp station on BTC8. How long is step 4 allowed to take?",
     {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Hello, what is the total assembly time of one BTC8 battery terminal clamp if you add all its steps "
     "up?", {"pattern": r"\b400\b|6 min\w* (and )?40"}),
    ("times", "Hi, the MIV2 routing sheet lists op 40. How much time is planned for it?",
     {"pattern": r"\b60\b|\b1 min"}),
    ("times", "Morning Lukas. For the microinverter, how long does step 3, the power board mounting, take?",
     {"pattern": r"\b75\b"}),
    ("times", "Hello, capacity planning here. What's the summed work content of the MIV2 microinverter, all "
     "operations together?", {"pattern": r"\b700\b|11 min\w* (and )?40"}),
    ("times", "Hi, on PWO4 the lid gets a bead of glue and is pressed down. What is the standard time for that "
     "step?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "Hello, how much time does one PWO4 power optimizer take from start to finish, adding up every "
     "step?", {"pattern": r"\b405\b|6 min\w* (and )?45"}),

    # counts
    ("counts", "Hi, for the new display boards: how many steps does the BTC8 routing have?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Hello, quick count please. How many operations are on the MIV2 routing sheet?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "Hi Ola, we're sizing the shadow board for the power optimizer cell. How many different tools does "
     "PWO4 need?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "Hello, how many distinct part numbers appear in the SCC6 work instruction?",
     {"pattern": r"\b11\b|\beleven\b"}),
    ("counts", "Hi, the charge controller PDF: how many steps are in it?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "Morning, I'm counting tool positions again, this time for the microinverter. How many different "
     "tools are used on MIV2?", {"pattern": r"\b8\b|\beight\b"}),

    # products_using
    ("products_using", "Hi, one of our torque drivers is going out for calibration. Which products use a torque "
     "driver?", {"pattern": prods(MIV2, SCC6), "none": ["BTC8", "PWO4"]}),
    ("products_using", "Hello, the heat gun on line 2 broke this morning. Which of our products need a heat gun?",
     {"pattern": prods(BTC8, PWO4), "none": ["MIV2", "SCC6"]}),
    ("products_using", "Hi, which products are built with the torque wrench? I want to know what stops if it "
     "fails.", {"pattern": prods(BTC8, SCC6), "none": ["MIV2", "PWO4"]}),
    ("products_using", "Hello Ines, we might share the cover press between cells. Which products use the cover "
     "press?", {"pattern": prods(BTC8, SCC6), "none": ["MIV2", "PWO4"]}),
    ("products_using", "Hi, the supplier of the spring washers p8708 announced a delay. Which products are "
     "affected?", {"pattern": prods(BTC8, SCC6), "none": ["MIV2", "PWO4"]}),
    ("products_using", "Hello, cable ties p8727 are on backorder. In which products do we use them?",
     {"pattern": prods(MIV2, PWO4), "none": ["BTC8", "SCC6"]}),

    # loose_step
    ("loose_step", "Hi, on the BTC8 clamp there's the step where the red cap gets clicked on over the clamp. Which "
     "tool does the operator use for it?", {"all": ["cover press"]}),
    ("loose_step", "Hello, on the microinverter, the bit where the box gets filled with silicone: which step is "
     "that?", {"all": ["Pot electronics"]}),
    ("loose_step", "Hi, MIV2 again: where the leads inside get bundled together, what tool is that done with?",
     {"all": ["tie gun"]}),
    ("loose_step", "Morning. On PWO4, the step where the pigtails get plugged into the board: which step is it, and "
     "how many leads go in?", {"all": ["Connect MC4 leads"], "pattern": r"\b4\b|\bfour\b"}),
    ("loose_step", "Hi, on the charge controller, what tool do they use when the blade fuse is pushed into its "
     "holder?", {"all": ["fuse puller"]}),
    ("loose_step", "Hello, on SCC6 the unit is hooked up to the PV simulator to check the charging current. Which "
     "step number is that?", {"all": ["Charge test"], "pattern": r"\b8\b|\beighth\b"}),

    # part_ref
    ("part_ref", "Hi, I found a bag labelled p8744 at the charge controller bench. What is that part?",
     {"all": ["blade fuse"]}),
    ("part_ref", "Hello, how many of part p8762 go into one PWO4?", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Hi, on the microinverter, at which step is p8730 used, and how many of it?",
     {"all": ["Close lid"], "pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "Morning, what is p8721 and where does it go in the MIV2 build?",
     {"all": ["thermal pad", "Apply thermal pad"]}),
    ("part_ref", "Hello, how many p8727 does one power optimizer PWO4 take?", {"pattern": r"\b2\b|\btwo\b"}),

    # refuse
    ("refuse", "Hi, the SCC6 line starts Monday. How long does the charge test take per unit?", {"refuse": True}),
    ("refuse", "Hello, capacity planning: what is the total assembly time of one SCC6 charge controller?",
     {"refuse": True}),
    ("refuse", "Hi, on the BTC8 clamp, how long does the wave soldering of the lug take?", {"refuse": True}),
    ("refuse", "Hello, which tool is used to laser-mark the serial number on the PWO4 housing?", {"refuse": True}),
    ("refuse", "Hi, what's the part number of the cooling fan in the microinverter MIV2?", {"refuse": True}),
    ("refuse", "Hello, on the charge controller, which step applies the conformal coating to the control board?",
     {"refuse": True}),
    ("refuse", "Hi, how many MIV2 microinverters does line 3 produce per shift?", {"refuse": True}),
    ("refuse", "Hello, what torque should the heatsink bolts get on the SCC6?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()

"""Write questions.jsonl of the blind94 held-out set (run from this folder).

Facts the expectations use (checked with `kb show <ID> --json` after `kb ingest docs/`):

PPX8 pipette plunger (docs/ppx8-routing.md), 7 steps, total 390 s, precedence 1->2->3->5, 1->4->5, 5->6->7
  1 Clamp plunger rod 20 s rod fixture p8300 (base) | 2 Fit PTFE seal 35 s O-ring cone p8301
  3 Grease seal 25 s grease dispenser p8302 | 4 Mount return spring 40 s spring guide p8303
  5 Press push button 60 s arbor press p8304 | 6 Screw stop collar 90 s torque screwdriver p8305, 2x p8306
  7 Stroke test 120 s stroke gauge
CRL3 centrifuge rotor lid (docs/crl3-routing.xlsx), ops 10-80, total 335 s, 10->20->50->60, 10->30->40->60, 60->70->80
  10 Place lid shell 15 lid nest p8320 (base) | 20 Insert seal ring 30 O-ring cone p8301
  30 Press thread insert 45 arbor press p8321 | 40 Fit lid knob 25 knob wrench p8322
  50 Snap retaining clips 60 clip pliers 4x p8323 | 60 Screw cover plate 50 torque screwdriver p8325, 3x p8324
  70 Apply rating label 20 label printer p8326 | 80 Leak test 90 leak tester
MFK6 microscope focus knob (docs/mfk6-assembly.docx), 8 steps, no times, document order
  1 Mount knob hub hub fixture p8340 (base) | 2 Press bearing bushing arbor press p8341
  3 Insert focus shaft shaft guide p8342 | 4 Grease shaft grease dispenser p8302
  5 Stack friction washers ESD tweezers 3x p8343 | 6 Fit tension nut pin spanner p8345
  7 Pull on rubber grip grip expander p8344 | 8 Torque check torque gauge
VXM2 vortex mixer (docs/vxm2-assembly.txt), 8 steps, total 615 s, 1->2->3->6, 1->4->5, 2->5, 5->6->7->8
  1 Mount base housing 30 s assembly fixture p8360 (base) | 2 Install drive motor 120 s torque screwdriver p8361, 4x p8362
  3 Fit eccentric cam 45 s shaft press p8363 | 4 Mount speed board 60 s ESD tweezers p8364
  5 Solder motor leads 90 s soldering iron | 6 Fit cup head 40 s cup head wrench p8365, p8366
  7 Close bottom cover 50 s torque screwdriver p8367, 4x p8368 | 8 Run test 180 s tachometer
Shared: torque screwdriver (PPX8, CRL3, VXM2), arbor press (PPX8, CRL3, MFK6), O-ring cone and PTFE O-ring p8301
(PPX8, CRL3), grease dispenser and silicone grease p8302 (PPX8, MFK6), ESD tweezers (MFK6, VXM2).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no=()):
    """Whole-word lookahead pattern for the products that must be named, and `none` for the others."""
    e = {"pattern": "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)}
    if no:
        e["none"] = list(no)
    return e


Q = [
    # first_last
    ("first_last", "With respect to the pipette plunger PPX8, which operation is it with which the whole assembly sequence actually begins, before anything else is fitted?",
     {"all": ["Clamp plunger rod"]}),
    ("first_last", "When the plunger PPX8 is otherwise complete, what is then the very last operation which is carried out on it before it leaves the bench?",
     {"all": ["Stroke test"]}),
    ("first_last", "For the centrifuge rotor lid CRL3, in which operation does the routing sheet start, that is, what has the operator to do first of all?",
     {"all": ["Place lid shell"]}),
    ("first_last", "Which operation closes out the work instruction of the microscope focus knob MFK6, whereby I mean the final one in the sequence?",
     {"all": ["Torque check"]}),
    ("first_last", "On the vortex mixer VXM2, what is done as the opening operation, on which all the later steps then build?",
     {"all": ["Mount base housing"]}),
    ("first_last", "Could you tell me with which operation the CRL3 lid routing is finished, meaning the one that comes at the end after the labelling?",
     {"all": ["Leak test"]}),
    # product_tools
    ("product_tools", "I need for the tool crib a complete list: which tools are required over all steps of the pipette plunger PPX8, from the first clamping to the final test?",
     {"all": ["rod fixture", "O-ring cone", "grease dispenser", "spring guide", "arbor press", "torque screwdriver", "stroke gauge"]}),
    ("product_tools", "With respect to the rotor lid CRL3, which tools in total must be provided at the station so that every operation of the routing can be performed?",
     {"all": ["lid nest", "O-ring cone", "arbor press", "knob wrench", "clip pliers", "torque screwdriver", "label printer", "leak tester"]}),
    ("product_tools", "Which tools does one need for building the MFK6 focus knob, in which I include fixtures and the gauge used for the check at the end?",
     {"all": ["hub fixture", "arbor press", "shaft guide", "grease dispenser", "ESD tweezers", "pin spanner", "grip expander", "torque gauge"]}),
    ("product_tools", "Please list every tool that the assembly of the vortex mixer VXM2 calls for, whereby each tool may be named once even if it is used twice.",
     {"all": ["assembly fixture", "torque screwdriver", "shaft press", "ESD tweezers", "soldering iron", "cup head wrench", "tachometer"]}),
    ("product_tools", "Is there on the vortex mixer VXM2 a tool which is needed in more than one step, and if so, which tool is it that gets used repeatedly?",
     {"all": ["torque screwdriver"]}),
    # product_parts
    ("product_parts", "For kitting the pipette plunger PPX8, which part numbers does the complete bill of material over all steps contain?",
     {"ids": ["p8300", "p8301", "p8302", "p8303", "p8304", "p8305", "p8306"]}),
    ("product_parts", "Which parts, with their part numbers, go into the centrifuge rotor lid CRL3 when one takes all operations of the routing together?",
     {"ids": ["p8320", "p8301", "p8321", "p8322", "p8323", "p8324", "p8325", "p8326"]}),
    ("product_parts", "With respect to the MFK6 focus knob, I would like all the part numbers which are consumed in its assembly, the grease included.",
     {"ids": ["p8340", "p8341", "p8342", "p8302", "p8343", "p8344", "p8345"]}),
    ("product_parts", "What are all the parts, by part number, from which the vortex mixer VXM2 is built up, from the base housing to the rubber feet?",
     {"ids": ["p8360", "p8361", "p8362", "p8363", "p8364", "p8365", "p8366", "p8367", "p8368"]}),
    # before_after
    ("before_after", "On PPX8, which operations must be directly finished before the push button can be pressed onto the rod head, i.e. its immediate predecessors?",
     {"all": ["Grease seal", "Mount return spring"], "none": ["Stroke test", "Screw stop collar"]}),
    ("before_after", "Has on the pipette plunger PPX8 the return spring to be mounted already before the seal gets greased, with respect to the precedence in the routing?",
     {"yes": False}),
    ("before_after", "In the CRL3 routing, which operation follows directly on the insertion of the seal ring, in the sense that it has op 20 as its predecessor?",
     {"all": ["Snap retaining clips"], "none": ["Fit lid knob", "Press thread insert", "Leak test"]}),
    ("before_after", "Which operations of the rotor lid CRL3 have all to be completed, directly or via other steps, before the cover plate may be screwed on?",
     {"all": ["Place lid shell", "Insert seal ring", "Press thread insert", "Fit lid knob", "Snap retaining clips"],
      "none": ["Apply rating label", "Leak test"]}),
    ("before_after", "For the vortex mixer VXM2, what has to be done immediately before the motor leads can be soldered, meaning the steps on which the soldering directly depends?",
     {"all": ["Install drive motor", "Mount speed board"], "none": ["Fit eccentric cam", "Fit cup head"]}),
    ("before_after", "Must on VXM2 the eccentric cam already be fitted before one solders the motor leads to the board, according to the precedence given?",
     {"yes": False}),
    ("before_after", "In the MFK6 instruction, which operation comes immediately after the tension nut has been fitted onto the shaft end?",
     {"all": ["Pull on rubber grip"], "none": ["Stack friction washers"]}),
    # times
    ("times", "How long is the time allowance for step 6 of the pipette plunger PPX8, the one in which the stop collar is screwed on?",
     {"pattern": r"\b90\b|1[.,]5\s*min"}),
    ("times", "What is the total assembly time of the PPX8 plunger when one sums up all seven steps, in seconds or minutes?",
     {"pattern": r"\b390\b|6[.,]5\s*min"}),
    ("times", "With respect to the CRL3 lid, how much time is planned for the operation whereby the retaining clips are snapped into the rim?",
     {"pattern": r"\b60\b|\b1\s*min"}),
    ("times", "How long takes the whole routing of the centrifuge rotor lid CRL3, over all operations from 10 to 80 added together?",
     {"pattern": r"\b335\b"}),
    ("times", "On the vortex mixer, how many seconds are foreseen for soldering the leads of the motor onto the board?",
     {"pattern": r"\b90\b|1[.,]5\s*min"}),
    ("times", "What is the sum of all step times for the VXM2 vortex mixer, i.e. the total work content of one unit?",
     {"pattern": r"\b615\b|10[.,]25\s*min"}),
    ("times", "How long does the final run test of the VXM2 take, in which the mixer is run at full speed and checked for vibration?",
     {"pattern": r"\b180\b|\b3\s*min"}),
    # counts
    ("counts", "Of how many steps in total consists the assembly routing of the pipette plunger PPX8?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many operations has the MFK6 microscope focus knob instruction, counting from the hub mounting up to the final check?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "How many different tools are used altogether in the routing of the centrifuge rotor lid CRL3?",
     {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "With respect to the vortex mixer VXM2, how many distinct tools must be at hand, whereby a tool used in two steps counts only once?",
     {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "How many different part numbers appear in the assembly of the vortex mixer VXM2 over all of its steps?",
     {"pattern": r"\b9\b|\bnine\b"}),
    ("counts", "How many friction washers are stacked onto the shaft end of the focus knob MFK6 during its assembly?",
     {"pattern": r"\b3\b|\bthree\b"}),
    # products_using
    ("products_using", "In which of our products is the torque screwdriver needed at some step, so that I know where it has to be calibrated for?",
     prods(["PPX8", "CRL3", "VXM2"], ["MFK6"])),
    ("products_using", "Which products make use of the arbor press in their assembly, whereby any step at all counts?",
     prods(["PPX8", "CRL3", "MFK6"], ["VXM2"])),
    ("products_using", "For which products is the grease dispenser required, with respect to all the documented assembly processes?",
     prods(["PPX8", "MFK6"], ["CRL3", "VXM2"])),
    ("products_using", "The ESD tweezers, in the assembly of which products are they used?",
     prods(["MFK6", "VXM2"], ["PPX8", "CRL3"])),
    ("products_using", "Which products consume part p8302 in one of their steps?",
     prods(["PPX8", "MFK6"], ["CRL3", "VXM2"])),
    ("products_using", "In which products is the PTFE O-ring built in, so that a change of its supplier would affect them?",
     prods(["PPX8", "CRL3"], ["MFK6", "VXM2"])),
    # loose_step
    ("loose_step", "On PPX8 there is the bit where the spring gets slid over the shank of the rod; which tool is used for that?",
     {"all": ["spring guide"]}),
    ("loose_step", "For the CRL3 lid, the operation in which the brass insert is pushed into the middle of the lid, with which tool is it done?",
     {"all": ["arbor press"]}),
    ("loose_step", "On the focus knob MFK6, which tool do they use for the step whereby the rubber ring is stretched over the rim of the knob?",
     {"all": ["grip expander"]}),
    ("loose_step", "With respect to VXM2, what is the operation called in which the rubber insert goes into the cup, and which step number has it?",
     {"all": ["Fit cup head"], "pattern": r"\b6\b"}),
    ("loose_step", "In the lid CRL3 there is a step in which the sticker with the maximum speed gets put on; which part number is used there?",
     {"ids": ["p8326"]}),
    ("loose_step", "The step on the pipette plunger in which the plunger is cycled twenty times, which tool does the operator need for it?",
     {"all": ["stroke gauge"]}),
    # part_ref
    ("part_ref", "What is part p8343, and in which product is it used?",
     {"all": ["friction washer"], "pattern": r"\bMFK6\b"}),
    ("part_ref", "How many pieces of p8323 are fitted per unit of the centrifuge rotor lid CRL3?",
     {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "In which operation of the VXM2 is the part p8364 mounted?",
     {"all": ["Mount speed board"]}),
    ("part_ref", "With respect to PPX8, how many of the part p8306 are driven in, in the step where they are used?",
     {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "What kind of part is p8320, and which role does it play in the assembly of the CRL3 lid?",
     {"all": ["lid shell"], "pattern": r"\bbase\b"}),
    # refuse
    ("refuse", "To which tightening torque in newton metres are the set screws of the PPX8 stop collar to be driven in?",
     {"refuse": True}),
    ("refuse", "From which supplier is the DC motor of the vortex mixer VXM2 bought, and what does it cost per piece?",
     {"refuse": True}),
    ("refuse", "How long does the torque check at the end of the MFK6 focus knob take, in seconds, according to the instruction?",
     {"refuse": True}),
    ("refuse", "What is the first operation in the assembly of the bottle-top dispenser BTD7, with respect to its routing?",
     {"refuse": True}),
    ("refuse", "Up to which maximum rotor speed in rpm is the CRL3 lid rated, as it is printed on its rating label?",
     {"refuse": True}),
    ("refuse", "Which test pressure and which allowed pressure decay are to be used in the leak test of the rotor lid CRL3?",
     {"refuse": True}),
    ("refuse", "How many grams of silicone grease are to be applied on the focus shaft of MFK6 in the greasing step?",
     {"refuse": True}),
    ("refuse", "At what temperature in degrees Celsius must the soldering iron be set for soldering the motor leads of the VXM2?",
     {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for cat, q, e in Q:
            fh.write(json.dumps({"category": cat, "question": q, "expect": e}, ensure_ascii=False) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))

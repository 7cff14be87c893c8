"""Write questions.jsonl of the blind134 held-out set (run from this folder)."""

import json
from pathlib import Path


def allp(*ids):
    """Whole-word pattern: every product ID must appear."""
    return "(?s)^" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "whats the very first thing u do on the fhp4 feeder?", {"all": ["Mount hopper base"]}),
    ("first_last", "last step for the WFP8 pump?", {"all": ["Flow test"]}),
    ("first_last", "cage latch clt2 - which operation do we start with", {"all": ["Clamp latch plate"]}),
    ("first_last", "What does the CLT2 job end with?", {"all": ["Function check"]}),
    ("first_last", "How does assembly of the water fountain pump begin?", {"all": ["Seat pump housing"]}),
    ("first_last", "final operation on fhp4 before it goes out?", {"all": ["Dispense test"]}),
    # product_tools
    ("product_tools", "what tools do i need to build the feeder hopper FHP4",
     {"all": ["hopper jig", "electric screwdriver", "auger key", "clip pliers", "lid press", "portion scale"]}),
    ("product_tools", "Give me the complete tool list for the wfp8, nothing left out please",
     {"all": ["housing fixture", "impeller tweezers", "seal press", "electric screwdriver", "clip pliers",
              "dispensing gun", "flow meter"]}),
    ("product_tools", "which equipment has to be at the bench for the cage latch?",
     {"all": ["latch fixture", "spring hook", "rivet gun", "electric screwdriver", "go/no-go gauge"]}),
    ("product_tools", "what tool is used in the last step of fhp4", {"all": ["portion scale"]}),
    ("product_tools", "step 6 on the water pump, what tool does that take?", {"all": ["dispensing gun"]}),
    # product_parts
    ("product_parts", "list every part that goes into the FHP4 hopper",
     {"ids": ["p1250", "p1251", "p1252", "p1253", "p1254", "p1255", "p1256"]}),
    ("product_parts", "which parts do I have to pick for one WFP8?",
     {"ids": ["p1260", "p1261", "p1262", "p1263", "p1264", "p1252", "p1265", "p1266", "p1267"]}),
    ("product_parts", "parts for clt2 cage latch?",
     {"ids": ["p1280", "p1281", "p1282", "p1283", "p1284", "p1285", "p1252"]}),
    ("product_parts", "what parts go in at step 4 of the fountain pump", {"ids": ["p1264", "p1252"]}),
    # before_after
    ("before_after", "on the fhp4, what has to be done right before the lid gets snapped on?",
     {"all": ["Attach hopper bin"], "none": ["Insert auger screw", "Fit auger motor"]}),
    ("before_after", "can i connect the controller board on the feeder before the auger screw is in?", {"yes": False}),
    ("before_after", "What needs to be finished before I fit the stator coil on the WFP8?",
     {"all": ["Insert impeller", "Press shaft seal"], "none": ["Attach intake filter", "Pot cable gland", "Flow test"]}),
    ("before_after", "wfp8: which steps come directly after the stator coil is fitted",
     {"all": ["Attach intake filter", "Pot cable gland"], "none": ["Flow test", "Insert impeller"]}),
    ("before_after", "cage latch, whats done just before riveting the hinge pin?",
     {"all": ["Fit latch bolt"], "none": ["Screw on thumb handle", "Function check"]}),
    ("before_after", "Does the auger motor have to be fitted before the dispense test on the FHP4?", {"yes": True}),
    ("before_after", "does the shaft seal on the pump have to go in before the impeller?", {"yes": False}),
    # times
    ("times", "how long does the lid snapping take on fhp4", {"pattern": r"\b15\b"}),
    ("times", "time for step 6 of the feeder hopper?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "total assembly time for one FHP4", {"pattern": r"\b385\b"}),
    ("times", "how long is fitting the stator coil on wfp8", {"pattern": r"\b90\b|\b1\.5 min"}),
    ("times", "how many seconds does a whole WFP8 pump take to assemble?", {"pattern": r"\b400\b"}),
    ("times", "how long is the flow test", {"pattern": r"\b75\b"}),
    ("times", "on the fountain pump, how long does the bit where the gland gets filled with compound take?",
     {"pattern": r"\b120\b|\b2 min"}),
    # counts
    ("counts", "how many steps are there in the fhp4 routing?", {"pattern": r"\b7\b"}),
    ("counts", "number of steps for the cage latch", {"pattern": r"\b6\b"}),
    ("counts", "How many different tools does the WFP8 need?", {"pattern": r"\b7\b"}),
    ("counts", "how many different part numbers are in the clt2?", {"pattern": r"\b7\b"}),
    ("counts", "how many M3 screws go into one feeder hopper in total", {"pattern": r"\b4\b"}),
    ("counts", "how many distinct tools on the cage latch job?", {"pattern": r"\b5\b"}),
    # products_using
    ("products_using", "which products use the electric screwdriver?", {"pattern": allp("fhp4", "wfp8", "clt2")}),
    ("products_using", "what products need clip pliers", {"pattern": allp("fhp4", "wfp8"), "none": ["clt2"]}),
    ("products_using", "which products are the M3 screws used in?", {"pattern": allp("fhp4", "wfp8", "clt2")}),
    ("products_using", "Which products need a flow meter?", {"pattern": allp("wfp8"), "none": ["fhp4", "clt2"]}),
    ("products_using", "what product uses the latch fixture", {"pattern": allp("clt2"), "none": ["fhp4", "wfp8"]}),
    ("products_using", "where do we use rivets, which product?", {"pattern": allp("clt2"), "none": ["fhp4", "wfp8"]}),
    # loose_step
    ("loose_step", "which step is it on the feeder where the lid clicks shut?", {"all": ["Snap lid"]}),
    ("loose_step", "what tool do i grab for the bit where the rubber seal goes into the bore on the pump",
     {"all": ["seal press"]}),
    ("loose_step", "fhp4 - what do I use when the auger gets pushed onto the motor shaft?", {"all": ["auger key"]}),
    ("loose_step", "cage latch: the step where the spring gets hooked over the post, whats it called?",
     {"all": ["Insert torsion spring"]}),
    ("loose_step", "wfp8, filling the gland with potting stuff, which parts does that take",
     {"ids": ["p1266", "p1267"]}),
    ("loose_step", "on the clt2, when you open and close it twenty times, what tool is that?",
     {"all": ["go/no-go gauge"]}),
    # part_ref
    ("part_ref", "what is p1253", {"all": ["auger screw"]}),
    ("part_ref", "how many p1284 does the clt2 need?", {"pattern": r"\b2\b"}),
    ("part_ref", "whats p1265 for?", {"all": ["intake filter"]}),
    ("part_ref", "which step uses part p1256", {"all": ["Connect controller board"]}),
    ("part_ref", "How many of part p1252 go into one WFP8?", {"pattern": r"\b2\b"}),
    # refuse
    ("refuse", "how long does the cage latch take to assemble?", {"refuse": True}),
    ("refuse", "what torque do the screws on the feeder hopper get tightened to?", {"refuse": True}),
    ("refuse", "whats the minimum flow rate the WFP8 has to reach in the flow test", {"refuse": True}),
    ("refuse", "who supplies the auger motor?", {"refuse": True}),
    ("refuse", "what does a fountain pump cost to build", {"refuse": True}),
    ("refuse", "how many rivets go into the litter box sifter LBS3?", {"refuse": True}),
    ("refuse", "at what temperature does the potting compound cure?", {"refuse": True}),
    ("refuse", "what voltage does the fhp4 controller board run on?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(Path(__file__).resolve().parent / "questions.jsonl", "w") as f:
        for c, q, e in Q:
            f.write(json.dumps({"category": c, "question": q, "expect": e}) + "\n")
    print(len(Q))

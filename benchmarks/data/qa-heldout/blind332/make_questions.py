"""Write questions.jsonl of the blind332 held-out set (run from this folder).

Expectations follow docs/ as `kb show <ID> --json` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*ids: str) -> str:
    """A pattern naming every product in ids as a whole word, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{i}\b)" for i in ids)


PKC3_TOOLS = ["clutch fixture", "arbor press", "armature gauge", "lead hook", "spring winder",
              "E-ring applicator", "torque tester"]
TRA5_TOOLS = ["shaft nest", "tire press", "arbor press", "E-ring applicator", "cylindrical grinder",
              "dial indicator", "bag sealer"]
SPR7_TOOLS = ["assembly fixture", "arbor press", "tire expander", "shaft guide", "E-ring applicator",
              "torque tester"]
PRU6_TOOLS = ["cartridge fixture", "bushing pliers", "axle guide", "clutch fixture", "snap tool",
              "spring hook", "feed tester"]

Q = [
    # first_last (6)
    ("first_last", "whats the first thing u do on pkc3", {"all": ["Load clutch hub"]}),
    ("first_last", "pkc3 clutch, final op before its done?", {"all": ["Slip torque test"]}),
    ("first_last", "opening operation for the feed roller tra5", {"all": ["Load roller shaft"]}),
    ("first_last", "tra5 last op", {"all": ["Bag roller"]}),
    ("first_last", "how does the spr7 job end, whats the very last step", {"all": ["Check limiter torque"]}),
    ("first_last", "pru6 - which step do we start with", {"all": ["Seat roller holder"]}),
    # product_tools (5)
    ("product_tools", "what tools do i need at the bench for pkc3", {"all": PKC3_TOOLS}),
    ("product_tools", "list every tool on the tra5 routing pls", {"all": TRA5_TOOLS}),
    ("product_tools", "tooling for spr7, all of it", {"all": SPR7_TOOLS}),
    ("product_tools", "which tools does the pru6 line use", {"all": PRU6_TOOLS}),
    ("product_tools", "what equipment goes into building the paper tray feed roller", {"all": TRA5_TOOLS}),
    # product_parts (4)
    ("product_parts", "parts list for pkc3", {"ids": ["p10880", "p10881", "p10882", "p10883", "p10884", "p10885"]}),
    ("product_parts", "which part numbers get used on tra5", {"ids": ["p10885", "p10886", "p10887", "p10888", "p10889", "p10890"]}),
    ("product_parts", "give me the bom for the separation roller spr7", {"ids": ["p10885", "p10891", "p10892", "p10893", "p10894"]}),
    ("product_parts", "what comps go in a pru6", {"ids": ["p10888", "p10895", "p10896", "p10897", "p10898", "p10899"]}),
    # before_after (7)
    ("before_after", "everything that has to be done before winding the wrap spring on pkc3",
     {"all": ["Load clutch hub", "Press needle bearing", "Fit armature plate"],
      "none": ["Insert field coil", "Fit retaining rings", "Slip torque test"]}),
    ("before_after", "what comes right after the field coil goes in (pkc3)",
     {"all": ["Fit retaining rings"], "none": ["Wind wrap spring", "Fit armature plate", "Press needle bearing"]}),
    ("before_after", "before op 60 on tra5 what needs to be finished",
     {"all": ["Mount drive gear", "Grind tire surface"], "none": ["Bag roller"]}),
    ("before_after", "tra5 grinding the tires depends on what, everything upstream",
     {"all": ["Press on roller tires", "Load roller shaft"],
      "none": ["Press shaft bushings", "Mount drive gear", "Check runout", "Bag roller"]}),
    ("before_after", "spr7 what follows stretching the seperation tire on",
     {"all": ["Secure E-rings"], "none": ["Insert retard shaft", "Press torque limiter", "Mount roller core"]}),
    ("before_after", "all the steps that gotta be done before the retard shaft goes in, spr7",
     {"all": ["Mount roller core", "Press torque limiter"],
      "none": ["Stretch separation tire", "Secure E-rings", "Check limiter torque"]}),
    ("before_after", "pru6 what do i do next once the release lever is clipped on",
     {"all": ["Hook guide spring"], "none": ["Fit pick-up roller", "Snap bushings", "Seat roller holder"]}),
    # times (7)
    ("times", "total time for a pkc3", {"pattern": r"\b345\b|\b5\.75\b"}),
    ("times", "how long is the slip torque check on pkc3", {"pattern": r"\b120\b|\b2 ?min"}),
    ("times", "grinding op on tra5 how long", {"pattern": r"\b90\b|\b1\.5 ?min"}),
    ("times", "tra5 cycle time all ops added up", {"pattern": r"\b260\b|\b4\.33"}),
    ("times", "op 20 on tra5 how many secs", {"pattern": r"\b50\b"}),
    ("times", "how long to hook the guide spring in pru6", {"pattern": r"\b30\b|\b0\.5 ?min"}),
    ("times", "pru6 overall assembly time?", {"pattern": r"\b295\b|\b4\.9"}),
    # counts (6)
    ("counts", "how many steps in pkc3", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "number of ops on spr7", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different part numbers does tra5 have", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many tools does pru6 need", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "spr7 how many tools total", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many rubber tires go on each tra5", {"pattern": r"\b2\b|\btwo\b"}),
    # products_using (6)
    ("products_using", "which products need the arbor press",
     {"pattern": prods("pkc3", "tra5", "spr7"), "none": ["PRU6"]}),
    ("products_using", "what products use p10885", {"pattern": prods("pkc3", "tra5", "spr7"), "none": ["PRU6"]}),
    ("products_using", "where do we use the torque tester, which products",
     {"pattern": prods("pkc3", "spr7"), "none": ["TRA5", "PRU6"]}),
    ("products_using", "clutch fixture is used on which assemblies", {"pattern": prods("pkc3", "pru6"), "none": ["TRA5", "SPR7"]}),
    ("products_using", "which products take the shaft bushings p10888", {"pattern": prods("tra5", "pru6"), "none": ["PKC3", "SPR7"]}),
    ("products_using", "who uses the spring hook, which products",
     {"pattern": prods("pru6"), "none": ["PKC3", "TRA5", "SPR7"]}),
    # loose_step (6)
    ("loose_step", "on pkc3 which step has the coil wires going thru the notch", {"all": ["Insert field coil"]}),
    ("loose_step", "tra5 - the step where it goes in the esd bag, what op is that", {"pattern": r"\b70\b|bag roller"}),
    ("loose_step", "where do they measure the wobble on the tires (tra5)", {"all": ["Check runout"]}),
    ("loose_step", "spr7 which step do you pull the rubber over the core", {"all": ["Stretch separation tire"]}),
    ("loose_step", "the bit where u make sure the clutch only spins one way on pru6, what step", {"all": ["Function check"]}),
    ("loose_step", "what tool when the gear gets locked on, tra5", {"all": ["E-ring applicator"]}),
    # part_ref (5)
    ("part_ref", "what is p10897", {"all": ["one-way clutch"]}),
    ("part_ref", "p10882 whats that for", {"all": ["armature plate"]}),
    ("part_ref", "how many p10887 per tra5", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "qty of p10885 on the spr7", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step uses p10894", {"all": ["Insert retard shaft"]}),
    # refuse (8)
    ("refuse", "how long does spr7 take start to finish", {"refuse": True}),
    ("refuse", "secs to press the torque limiter on spr7", {"refuse": True}),
    ("refuse", "what slip torque should a pkc3 reach to pass", {"refuse": True}),
    ("refuse", "who supplies the rubber tires for tra5", {"refuse": True}),
    ("refuse", "what grit wheel goes on the grinder for tra5", {"refuse": True}),
    ("refuse", "max runout allowed on the tra5 tires", {"refuse": True}),
    ("refuse", "spring rate of the guide spring on pru6", {"refuse": True}),
    ("refuse", "first step on the fuser roller fr2", {"refuse": True}),
]


if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), dict(Counter(c for c, _, _ in Q)))

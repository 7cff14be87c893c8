"""Write questions.jsonl of the blind256 held-out set (run from this folder). Expectations follow docs/ and `kb show`."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent

FHD6_TOOLS = ["hub vise", "bearing press", "rubber mallet", "torque driver", "pin spanner", "truing stand"]
FWS2_TOOLS = ["assembly arbor", "pawl tweezers", "spring hook", "grease gun", "magnetic pickup", "pin spanner", "test axle"]
SFH5_TOOLS = ["hub vise", "bearing press", "thread chaser", "rubber mallet", "cone spanner", "chain whip",
              "freewheel tool", "truing stand"]

Q = [
    # first_last
    ("first_last", "what's the very first thing you do when building up an FHD6?", {"all": ["Clamp hub shell"]}),
    ("first_last", "FHD6 front hub - what's the last job before it's done?", {"all": ["Spin check"]}),
    ("first_last", "where do I start on the screw-on freewheel FWS2", {"all": ["Mount inner body"]}),
    ("first_last", "fws2, what do we wrap up with?", {"all": ["Click test"]}),
    ("first_last", "Kicking off an SFH5 flip-flop hub, what's step one?", {"all": ["Clamp hub shell"]}),
    ("first_last", "what's the final op on the sfh5", {"all": ["Spin check"]}),
    # product_tools
    ("product_tools", "what tools do I need laid out for the FHD6 build?", {"all": FHD6_TOOLS}),
    ("product_tools", "list every tool that gets used putting the FWS2 freewheel together", {"all": FWS2_TOOLS}),
    ("product_tools", "gimme the full tool list for the flip-flop hub SFH5", {"all": SFH5_TOOLS}),
    ("product_tools", "do I need a torque driver anywhere on the SFH5?", {"yes": False}),
    ("product_tools", "is there a pin spanner in the FHD6 job?", {"yes": True}),
    # product_parts
    ("product_parts", "which parts go into an FHD6, all of them?",
     {"ids": ["p4840", "p4841", "p4842", "p4843", "p4844", "p4845", "p4846"]}),
    ("product_parts", "what's the bill of parts for the FWS2 freewheel",
     {"ids": ["p4847", "p4848", "p4849", "p4850", "p4851", "p4852", "p4853"]}),
    ("product_parts", "every part I have to pull from stock to build one SFH5?",
     {"ids": ["p4854", "p4841", "p4855", "p4856", "p4857", "p4858", "p4859", "p4850"]}),
    ("product_parts", "on the sfh5, what parts go on when the fixed cog gets mounted?", {"ids": ["p4857", "p4858"]}),
    # before_after
    ("before_after", "FHD6: what has to be finished right before the end caps go on?",
     {"all": ["Mount rotor adapter", "Set preload collar"], "none": ["Spin check"]}),
    ("before_after", "once the bearings are pressed on the FHD6, what's the very next thing?",
     {"all": ["Insert axle"], "none": ["Mount rotor adapter", "Spin check"]}),
    ("before_after", "on the FHD6 do the bearings have to be pressed before I bolt the rotor adapter on?", {"yes": False}),
    ("before_after", "everything that's got to be done on the FHD6 before you can spin check it?",
     {"all": ["Clamp hub shell", "Press bearings", "Insert axle", "Mount rotor adapter", "Set preload collar",
              "Fit end caps"]}),
    ("before_after", "sfh5 - which steps feed straight into mounting the fixed cog?",
     {"all": ["Chase cog threads", "Fit axle spacers"], "none": ["Screw on freewheel", "Spin check"]}),
    ("before_after", "SFH5, does chasing the cog threads have to wait till the axle's in?", {"yes": False}),
    ("before_after", "on the FWS2 what comes after greasing the ratchet", {"all": ["Load steel balls"], "none": ["Fit pawls"]}),
    # times
    ("times", "how long does step 4 on the FHD6 take?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "total build time for one FHD6 front hub?", {"pattern": r"\b370\b|6 min(utes)? (and )?10|6\.17"}),
    ("times", "what's the whole SFH5 gonna take me, start to finish", {"pattern": r"\b380\b|6 min(utes)? (and )?20|6\.33"}),
    ("times", "how many seconds for mounting the fixed cog and lockring on the sfh5?", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "how long is the spin check on the FHD6", {"pattern": r"\b90\b|1\.5 min"}),
    ("times", "time for pressing the bearings into the SFH5 shell?", {"pattern": r"\b50\b"}),
    ("times", "FHD6 - how long to get the preload collar set?", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "how many steps in the FHD6 routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many ops is the FWS2 freewheel?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of steps to build an sfh5?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different tools does the FHD6 need?", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many distinct tools on the SFH5 bench?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different parts go into the FWS2?", {"pattern": r"\b7\b|\bseven\b"}),
    # products_using
    ("products_using", "which hubs need the bearing press?",
     {"all": ["FHD6", "SFH5"], "none": ["FWS2"]}),
    ("products_using", "what products do we use the pin spanner on?", {"all": ["FHD6", "FWS2"], "none": ["SFH5"]}),
    ("products_using", "which builds use the 6902 cartridge bearings?", {"all": ["FHD6", "SFH5"], "none": ["FWS2"]}),
    ("products_using", "where does the freehub grease get used?", {"all": ["FWS2", "SFH5"], "none": ["FHD6"]}),
    ("products_using", "which of our products get spun up on the truing stand?", {"all": ["FHD6", "SFH5"], "none": ["FWS2"]}),
    ("products_using", "what builds is the chain whip used on?", {"all": ["SFH5"], "none": ["FHD6", "FWS2"]}),
    # loose_step
    ("loose_step", "fhd6, what tool for the bit where the disc adapter gets bolted down?", {"all": ["torque driver"]}),
    ("loose_step", "FWS2 - which step is where the balls get dropped in?", {"all": ["Load steel balls"]}),
    ("loose_step", "on the SFH5, what do I use when the freewheel gets threaded on?", {"all": ["freewheel tool"]}),
    ("loose_step", "fws2, what tool when the spring ring goes round the pawls?", {"all": ["spring hook"]}),
    ("loose_step", "which part goes in when you tap the axle through on the FHD6?", {"ids": ["p4842"]}),
    ("loose_step", "on the sfh5 which step cleans up the threads for the cog?", {"all": ["Chase cog threads"]}),
    # part_ref
    ("part_ref", "what is p4853?", {"all": ["bearing cone"]}),
    ("part_ref", "how many p4851 go in one FWS2?", {"pattern": r"\b24\b"}),
    ("part_ref", "what's p4844 for", {"all": ["rotor bolt"]}),
    ("part_ref", "how many of p4845 does an FHD6 take?", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "which step uses p4859?", {"all": ["Screw on freewheel"]}),
    # refuse
    ("refuse", "how long does it take to build one FWS2 freewheel?", {"refuse": True}),
    ("refuse", "what torque do the rotor bolts on the FHD6 get?", {"refuse": True}),
    ("refuse", "what brand of grease are we supposed to use in the FWS2?", {"refuse": True}),
    ("refuse", "how many FHD6 hubs do we build per shift?", {"refuse": True}),
    ("refuse", "what's the spoke count on the SFH5 flanges?", {"refuse": True}),
    ("refuse", "how much does the single-speed freewheel cost us?", {"refuse": True}),
    ("refuse", "who supplies the cartridge bearings?", {"refuse": True}),
    ("refuse", "how long is the click test on the FWS2?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))

"""Write questions.jsonl of the blind696 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*products: str) -> str:
    """A whole-word pattern that needs every product named, in any order."""
    return "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in products)


SSW6_TOOLS = ["housing nest", "ESD tweezers", "grease brush", "wire snap tool", "clip pliers", "torque driver",
              "key force tester"]
PCL4_TOOLS = ["forming die", "bending press", "deburring tool", "pad applicator", "arbor press", "torque driver",
              "go/no-go gauge", "label printer"]
SWK9_TOOLS = ["wire cutter", "bending jig", "bending press", "grease brush", "clip pliers", "ESD tweezers",
              "surface plate", "packing table"]
SSW6_PARTS = ["p16940", "p16941", "p16942", "p16943", "p16944", "p16945"]
PCL4_PARTS = ["p16946", "p16947", "p16948", "p16945", "p16949", "p16950"]
SWK9_PARTS = ["p16951", "p16943", "p16952", "p16953", "p16954"]

Q = [
    # first_last
    ("first_last", "whats the 1st op on ssw6?", {"all": ["Load stabilizer housing"]}),
    ("first_last", "ssw6 wraps up with which op", {"all": ["Rattle test"]}),
    ("first_last", "pcl4 starts w/ what", {"all": ["Load clip blank"]}),
    ("first_last", "final step on the pcl4 plate clips?", {"all": ["Bag and label"]}),
    ("first_last", "swk9 - first job at the bench?", {"all": ["Cut wire blank"]}),
    ("first_last", "what do we end swk9 on", {"all": ["Pack wire"]}),
    # product_tools
    ("product_tools", "all the tools for ssw6 pls", {"all": SSW6_TOOLS}),
    ("product_tools", "tool list pcl4?", {"all": PCL4_TOOLS}),
    ("product_tools", "what do i need tooling-wise to build swk9", {"all": SWK9_TOOLS}),
    ("product_tools", "which tools does the switch plate clip line need", {"all": PCL4_TOOLS,
                                                                            "none": ["key force tester", "wire cutter"]}),
    ("product_tools", "spacebar wire - every tool on it?", {"all": SWK9_TOOLS,
                                                          "none": ["torque driver", "key force tester"]}),
    # product_parts
    ("product_parts", "parts list for ssw6", {"ids": SSW6_PARTS}),
    ("product_parts", "what parts go into a pcl4", {"ids": PCL4_PARTS}),
    ("product_parts", "swk9 bom? part numbers only", {"ids": SWK9_PARTS}),
    ("product_parts", "gimme all the parts on the screw-in stabilizer", {"ids": SSW6_PARTS}),
    # before_after
    ("before_after", "ssw6: what has to be finished before the wire gets snapped into the housing?",
     {"all": ["Insert stem slider", "Grease wire ends"],
      "none": ["Fit retainer clips", "Fasten stabilizer screws", "Rattle test"]}),
    ("before_after", "ssw6 what comes right after step 5",
     {"all": ["Fasten stabilizer screws"], "none": ["Snap wire into housing", "Insert stem slider", "Grease wire ends"]}),
    ("before_after", "pcl4 - everything that needs doing before the locating pin goes in?",
     {"all": ["Load clip blank", "Form spring tabs", "Deburr edges", "Apply damping pad"],
      "none": ["Fit clamp screw", "Gauge tab height", "Bag and label"]}),
    ("before_after", "on pcl4 do the spring tabs have to be formed before deburring?", {"yes": False}),
    ("before_after", "pcl4 whats next once the damping pad is stuck on",
     {"all": ["Press locating pin"], "none": ["Deburr edges", "Load clip blank", "Form spring tabs"]}),
    ("before_after", "swk9 which op is done just ahead of fitting the stem inserts",
     {"all": ["Lube wire tips"], "none": ["Mount silicone dampers", "Check straightness", "Pack wire"]}),
    ("before_after", "swk9 after the tips are flattened whats still left to do?",
     {"all": ["Lube wire tips", "Fit stem inserts", "Mount silicone dampers", "Check straightness", "Pack wire"],
      "none": ["Cut wire blank", "Bend wire legs"]}),
    # times
    ("times", "how long is step 3 on ssw6", {"pattern": r"\b60\b|\b1(\.0)? ?min"}),
    ("times", "ssw6 rattle test, how long?", {"pattern": r"\b120\b|\b2(\.0)? ?min"}),
    ("times", "total build time ssw6?", {"pattern": r"\b330\b|\b5\.5 ?min"}),
    ("times", "pcl4 op 60 how many secs", {"pattern": r"\b22\b"}),
    ("times", "time to check the tab height w/ the gauge on pcl4?", {"pattern": r"\b30\b"}),
    ("times", "pcl4 all ops added up, how long per clip", {"pattern": r"\b152\b"}),
    ("times", "how long does snapping the wire in take on ssw6", {"pattern": r"\b40\b"}),
    # counts
    ("counts", "how many steps in ssw6", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "# of ops on pcl4?", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many tools does swk9 use", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many different parts in pcl4", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "ssw6 - number of tools?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different part numbers on swk9", {"pattern": r"\b5\b|\bfive\b"}),
    # products_using
    ("products_using", "which products use the torque driver", {"pattern": both("ssw6", "pcl4"), "none": ["swk9"]}),
    ("products_using", "who uses the bending press?", {"pattern": both("pcl4", "swk9"), "none": ["ssw6"]}),
    ("products_using", "grease brush - which products", {"pattern": both("ssw6", "swk9"), "none": ["pcl4"]}),
    ("products_using", "where is p16945 used", {"pattern": both("ssw6", "pcl4"), "none": ["swk9"]}),
    ("products_using", "which builds need p16943", {"pattern": both("ssw6", "swk9"), "none": ["pcl4"]}),
    ("products_using", "esd tweezers get used on what products", {"pattern": both("ssw6", "swk9"), "none": ["pcl4"]}),
    # loose_step
    ("loose_step", "ssw6 which step is the one where the slider drops in", {"all": ["Insert stem slider"]}),
    ("loose_step", "on pcl4 whats the step where the foam goes on the underside?", {"all": ["Apply damping pad"]}),
    ("loose_step", "swk9 the bit where the rubber dampers slide onto the legs - what tool?", {"all": ["ESD tweezers"]}),
    ("loose_step", "pcl4 when we clean up the sharp edges which tool is that", {"all": ["deburring tool"]}),
    ("loose_step", "the noise check on ssw6, what tool do they use", {"all": ["key force tester"]}),
    ("loose_step", "what step # is it where the wire gets rolled on the plate, swk9", {"pattern": r"\b7\b"}),
    # part_ref
    ("part_ref", "what is p16948 for", {"all": ["locating pin"]}),
    ("part_ref", "how many p16944 per ssw6", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "p16952 whats that", {"all": ["stem insert"]}),
    ("part_ref", "how many of part p16945 on a pcl4?", {"pattern": r"\b1\b|\bone\b"}),
    ("part_ref", "p16954 goes in at which step", {"all": ["Pack wire"]}),
    # refuse
    ("refuse", "what torque do we set for the ssw6 screws", {"refuse": True}),
    ("refuse", "how long does a swk9 take start to finish", {"refuse": True}),
    ("refuse", "who supplies the foam pads for pcl4", {"refuse": True}),
    ("refuse", "whats a pcl4 clip cost us", {"refuse": True}),
    ("refuse", "how many ssw6 do we run per shift", {"refuse": True}),
    ("refuse", "what wire diameter is the swk9 wire", {"refuse": True}),
    ("refuse", "go/no-go limits for the tab height on pcl4?", {"refuse": True}),
    ("refuse", "first op on the hot-swap socket HS3?", {"refuse": True}),
]


def main() -> None:
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()

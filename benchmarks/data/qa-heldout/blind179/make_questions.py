"""Write questions.jsonl of the blind179 held-out set (run from this folder). Facts checked with `kb show --json`."""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent
CVK = ["p6260", "p6261", "p6262", "p6263", "p6264", "p6265"]
QCX = ["p6263", "p6270", "p6271", "p6272", "p6273", "p6274", "p6275"]
FCR = ["p6263", "p6280", "p6281", "p6282", "p6283", "p6284", "p6285", "p6286"]

Q = [
    # first_last
    ("first_last", "What's the very first thing done when building a CVK27 check valve cartridge?", {"all": ["Load cartridge body"]}),
    ("first_last", "Which operation closes out the CVK27 routing?", {"all": ["Cracking pressure test"]}),
    ("first_last", "qcx34 coupler - where does the routing start?", {"all": ["Clamp coupler body"]}),
    ("first_last", "What is the final operation before a QCX34 leaves the line?", {"all": ["Leak test"]}),
    ("first_last", "On the flow control valve FCR52, which step comes first?", {"all": ["Mount valve body"]}),
    ("first_last", "How does the FCR52 process end, i.e. what's the last operation?", {"all": ["Flow test"]}),
    # product_tools
    ("product_tools", "Give me the full tool list for assembling CVK27.",
     {"all": ["body fixture", "seat press", "assembly tweezers", "O-ring cone", "torque wrench", "hydraulic test bench"]}),
    ("product_tools", "Which equipment does the QCX34 routing call for across all its operations?",
     {"all": ["vice fixture", "assembly tweezers", "O-ring cone", "pick tool", "torque wrench", "cap press", "hydraulic test bench"]}),
    ("product_tools", "What tooling do I need at the station to build FCR52 valves?",
     {"all": ["body fixture", "needle driver", "magnetic pick", "assembly tweezers", "O-ring cone", "torque wrench",
              "label applicator", "flow test bench"]}),
    ("product_tools", "For FCR52, which tools are used in steps 1 to 4?",
     {"all": ["body fixture", "needle driver", "magnetic pick", "assembly tweezers"], "none": ["torque wrench", "label applicator"]}),
    ("product_tools", "Does anyone need a torque wrench on the QCX34 coupler line?", {"yes": True}),
    # product_parts
    ("product_parts", "Pull up the bill of materials for the CVK27 cartridge.", {"ids": CVK}),
    ("product_parts", "Which part numbers go into one QCX34 screw-to-connect coupler?", {"ids": QCX}),
    ("product_parts", "List every component of the FCR52 flow control valve with its part number.", {"ids": FCR}),
    ("product_parts", "What is the base part the QCX34 is built on?", {"ids": ["p6270"], "all": ["coupler body"]}),
    # before_after
    ("before_after", "On CVK27, which operations have to be finished directly before the spring retainer is screwed in?",
     {"all": ["Fit O-rings", "Insert return spring"], "none": ["Cracking pressure test"]}),
    ("before_after", "Everything that must be complete, directly or indirectly, before CVK27 step 6 can start?",
     {"all": ["Load cartridge body", "Press valve seat", "Insert poppet", "Fit O-rings", "Insert return spring"],
      "none": ["Cracking pressure test"]}),
    ("before_after", "After the valve seat is pressed on CVK27, what's the next operation that depends on it?",
     {"all": ["Insert poppet"], "none": ["Fit O-rings", "Cracking pressure test"]}),
    ("before_after", "In the CVK27 routing, does inserting the return spring have to wait for the O-rings?", {"yes": False}),
    ("before_after", "What are the immediate predecessors of screwing on the sleeve for QCX34?",
     {"all": ["Fit poppet spring", "Mount backup ring"], "none": ["Insert valve poppet", "Leak test"]}),
    ("before_after", "QCX34: the backup ring can only be mounted once what has been done?",
     {"all": ["Fit O-rings"], "none": ["Insert valve poppet", "Fit poppet spring"]}),
    ("before_after", "For FCR52, what operation follows right after the check ball goes in?",
     {"all": ["Insert bypass spring"], "none": ["Flow test"]}),
    # times
    ("times", "How long is step 2 on the CVK27 routing?", {"pattern": r"\b45\b"}),
    ("times", "What's the touch time for screwing in the spring retainer on CVK27?", {"pattern": r"\b90\b|1[.,]5 min"}),
    ("times", "Total assembly effort for one CVK27, all operations added up?", {"pattern": r"\b390\b|6[.,]5 min"}),
    ("times", "How much time does the cracking pressure test take on CVK27?", {"pattern": r"\b120\b|\b2 min"}),
    ("times", "What's the standard time of op 70 on the QCX34 sheet?", {"pattern": r"\b10\b"}),
    ("times", "If you sum all the QCX34 operation times, what do you get?", {"pattern": r"\b280\b|4 min\w* (and )?40"}),
    ("times", "Duration of the backup ring operation on the coupler QCX34?", {"pattern": r"\b25\b"}),
    # counts
    ("counts", "How many operations are in the CVK27 routing?", {"pattern": r"\b7\b|seven"}),
    ("counts", "Number of steps to build a QCX34?", {"pattern": r"\b8\b|eight"}),
    ("counts", "How many different part numbers does the FCR52 use?", {"pattern": r"\b8\b|eight"}),
    ("counts", "How many distinct tools are needed for CVK27?", {"pattern": r"\b6\b|six"}),
    ("counts", "How many different tools does the QCX34 routing sheet name?", {"pattern": r"\b7\b|seven"}),
    ("counts", "FCR52 — how many work steps in total?", {"pattern": r"\b8\b|eight"}),
    # products_using
    ("products_using", "Which of our products need the body fixture?", {"all": ["CVK27", "FCR52"], "none": ["QCX34"]}),
    ("products_using", "Where is the hydraulic test bench used, which products?", {"all": ["CVK27", "QCX34"], "none": ["FCR52"]}),
    ("products_using", "Which products have O-ring p6263 in their bill of materials?", {"all": ["CVK27", "QCX34", "FCR52"]}),
    ("products_using", "Which assemblies are tightened with the torque wrench?", {"all": ["CVK27", "QCX34", "FCR52"]}),
    ("products_using", "What products use assembly tweezers somewhere in the routing?", {"all": ["CVK27", "QCX34", "FCR52"]}),
    ("products_using", "Which product needs the cap press?",
     {"all": ["QCX34"], "none": ["CVK27", "FCR52"]}),
    # loose_step
    ("loose_step", "On CVK27, what do we use to push the seat into the body?", {"all": ["seat press"]}),
    ("loose_step", "How long does pressurising the QCX34 to check it for leaks take?", {"pattern": r"\b90\b"}),
    ("loose_step", "FCR52: what tool drops the little ball into the bypass channel?", {"all": ["magnetic pick"]}),
    ("loose_step", "On the FCR52, which parts go on in the step where the knob is fitted?", {"ids": ["p6284", "p6285"]}),
    ("loose_step", "QCX34 — which part is used when the sleeve gets threaded onto the body?", {"ids": ["p6274"]}),
    ("loose_step", "CVK27: once the spring is sitting on the poppet, what's the next job?",
     {"all": ["Screw in spring retainer"], "none": ["Cracking pressure test"]}),
    # part_ref
    ("part_ref", "What is p6273 for?", {"all": ["backup ring"]}),
    ("part_ref", "How many of part p6263 are needed per FCR52?", {"pattern": r"\b3\b|three"}),
    ("part_ref", "what's p6282", {"all": ["check ball"]}),
    ("part_ref", "In which CVK27 operation does p6265 get fitted?", {"all": ["spring retainer"]}),
    ("part_ref", "Quantity of p6263 on one CVK27?", {"pattern": r"\b2\b|two"}),
    # refuse
    ("refuse", "How many operators do we need to staff the CVK27 line?", {"refuse": True}),
    ("refuse", "What does one QCX34 coupler cost to build?", {"refuse": True}),
    ("refuse", "What is the lead time for building one FCR52 flow control valve?", {"refuse": True}),
    ("refuse", "What torque is the threaded sleeve on QCX34 tightened to?", {"refuse": True}),
    ("refuse", "Who supplies the O-rings for the check valve cartridge?", {"refuse": True}),
    ("refuse", "How many CVK27 cartridges do we ship per shift?", {"refuse": True}),
    ("refuse", "How long does the flow test take on FCR52?", {"refuse": True}),
    ("refuse", "What material is the FCR52 valve body made of?", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    from collections import Counter
    print(len(Q), Counter(c for c, _, _ in Q))

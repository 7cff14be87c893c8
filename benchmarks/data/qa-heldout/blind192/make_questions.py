"""Write questions.jsonl of the blind192 held-out set (run from this folder).

Expectations follow the committed documents as `kb show <ID> --json` stores them (times in seconds).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(yes, no):
    """Whole-word pattern: every product in `yes` named; `no` must not appear."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p.lower()}\b)" for p in yes)
    return {"pattern": pat, "none": list(no)}


Q = [
    # first_last
    ("first_last", "whats the very first thing done on XTC7?", {"all": ["Load cover moulding"]}),
    ("first_last", "last op on the display window frame xwf3 pls", {"all": ["Visual inspection"]}),
    ("first_last", "Battery compartment XBC5 - where do we start", {"all": ["Mount battery tray"]}),
    ("first_last", "what's the final step for xmb2 before it leaves the cell", {"all": ["Insulation test"]}),
    ("first_last", "terminal cover xtc7, what do they finish with??", {"all": ["Leak test"]}),
    ("first_last", "new guy on base housing XMB2 asks what he does first", {"all": ["Load base housing"]}),
    # product_tools
    ("product_tools", "list every tool I need at the xtc7 line",
     {"all": ["cover nest", "heat staking press", "gasket roller", "ESD tweezers", "crimp pliers",
              "label printer", "leak tester"]}),
    ("product_tools", "tools for XWF3 all of them",
     {"all": ["frame fixture", "adhesive dispenser", "vacuum gripper", "ESD tweezers", "UV curing lamp",
              "arbor press", "torque driver", "inspection lamp"]}),
    ("product_tools", "Setting up the battery compartment station tomorrow, what tooling has to be there?",
     {"all": ["assembly fixture", "contact pliers", "snap fixture", "soldering iron", "cell gripper",
              "torque driver", "multimeter"]}),
    ("product_tools", "which tools does the meter base housing use",
     {"all": ["base fixture", "arbor press", "block inserter", "torque driver", "vent press", "label printer",
              "hipot tester"]}),
    ("product_tools", "Wich tool for op60 XWF3??", {"all": ["arbor press"]}),
    # product_parts
    ("product_parts", "all part numbers in the XTC7 terminal cover?",
     {"ids": ["p7240", "p7241", "p7242", "p7243", "p7244", "p7245"]}),
    ("product_parts", "bill of material for xwf3, just the parts",
     {"ids": ["p7250", "p7251", "p7252", "p7253", "p7254", "p7255", "p7256"]}),
    ("product_parts", "what parts go into the battery compartment",
     {"ids": ["p7260", "p7261", "p7262", "p7263", "p7264", "p7265", "p7256"]}),
    ("product_parts", "XMB2 parts list?",
     {"ids": ["p7270", "p7271", "p7272", "p7273", "p7274", "p7245"]}),
    # before_after
    ("before_after", "on xtc7 what has to be done directly before they thread the wire seal",
     {"all": ["Fit sealing gasket", "Clip captive screws"], "none": ["Apply rating label", "Leak test"]}),
    ("before_after", "whats next after the cure on xwf3",
     {"all": ["Fit optical port ring"], "none": ["Screw mounting bracket", "Visual inspection"]}),
    ("before_after", "XWF3 op 50 - everything that must be finished before it, all the way back",
     {"all": ["Load frame", "Dispense adhesive", "Place window", "Insert light pipes"],
      "none": ["Fit optical port ring", "Screw mounting bracket", "Visual inspection"]}),
    ("before_after", "battery compartment: which steps need to be done before soldering the flex cable?",
     {"all": ["Insert spring contacts", "Fit cell clip"],
      "none": ["Insert lithium cell", "Close battery lid", "Voltage check"]}),
    ("before_after", "can we put the lithium cell in XBC5 before the flex cable is soldered?", {"yes": False}),
    ("before_after", "xmb2 after the terminal block goes in, what comes right after",
     {"all": ["Tighten terminal screws"], "none": ["Fit pressure vent", "Apply rating label", "Insulation test"]}),
    ("before_after", "Do the captive screws on the terminal cover have to wait for the brass inserts to be staked?",
     {"yes": False}),
    # times
    ("times", "how long is the heat staking on XTC7", {"pattern": r"\b90\b|1[.,]5 ?min"}),
    ("times", "total time for one terminal cover xtc7?", {"pattern": r"\b360\b|\b6 ?min"}),
    ("times", "XWF3 op 50 time", {"pattern": r"\b60\b|\b1 ?min"}),
    ("times", "what's the total work content on the window frame", {"pattern": r"\b255\b|4[.,]25 ?min"}),
    ("times", "how lng is the gasket step on the terminal cover", {"pattern": r"\b45\b"}),
    ("times", "Base housing, step 4, how many seconds", {"pattern": r"\b120\b"}),
    ("times", "how long does a whole XMB2 take start to finish", {"pattern": r"\b420\b|\b7 ?min"}),
    # counts
    ("counts", "how many ops on xwf3", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "number of steps in the meter base housing routing?", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "XTC7 - how many different tools in total", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "how many different part numbers does XBC5 have", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "count of tools for the display window frame", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "how many brass inserts go in one terminal cover", {"pattern": r"\b4\b|\bfour\b"}),
    # products_using
    ("products_using", "which products use the torque driver", prods(["XWF3", "XBC5", "XMB2"], ["XTC7"])),
    ("products_using", "ESD tweezers - what products need them?", prods(["XTC7", "XWF3"], ["XBC5", "XMB2"])),
    ("products_using", "where is the arbor press used", prods(["XWF3", "XMB2"], ["XTC7", "XBC5"])),
    ("products_using", "if the label printer breaks down, which products are stuck?",
     prods(["XTC7", "XMB2"], ["XWF3", "XBC5"])),
    ("products_using", "self tapping screws go into which products", prods(["XWF3", "XBC5"], ["XTC7", "XMB2"])),
    ("products_using", "which meter parts get the rating label", prods(["XTC7", "XMB2"], ["XWF3", "XBC5"])),
    # loose_step
    ("loose_step", "terminal cover, the bit where the seal loop gets crimped - which step is that",
     {"pattern": r"thread wire seal|\bstep 5\b"}),
    ("loose_step", "on xwf3 which op is the one where the glue bead goes round the rebate",
     {"pattern": r"dispense adhesive|\bop ?20\b"}),
    ("loose_step", "battery compartment: what tool when the lid gets closed up", {"all": ["torque driver"]}),
    ("loose_step", "XMB2 the hi-pot thing, what step number is it", {"pattern": r"\b7\b"}),
    ("loose_step", "what part goes in when they push the little membrane into the side wall on the base housing",
     {"ids": ["p7274"]}),
    ("loose_step", "XTC7 where the foam gasket gets rolled into the groove - which tool?",
     {"all": ["gasket roller"]}),
    # part_ref
    ("part_ref", "what is p7264", {"all": ["lithium cell"]}),
    ("part_ref", "how many p7273 on one base housing", {"pattern": r"\b6\b|\bsix\b"}),
    ("part_ref", "p7252 whats that for", {"all": ["polycarbonate window"]}),
    ("part_ref", "qty of p7241??", {"pattern": r"\b4\b|\bfour\b"}),
    ("part_ref", "Which step uses p7254?", {"all": ["Fit optical port ring"]}),
    # refuse
    ("refuse", "how long does the whole battery compartment XBC5 take?", {"refuse": True}),
    ("refuse", "cycle time for the solder step on xbc5", {"refuse": True}),
    ("refuse", "what torque do the bracket screws on XWF3 get", {"refuse": True}),
    ("refuse", "who supplies the lithium cells for the battery compartment", {"refuse": True}),
    ("refuse", "what UV wavelength for the cure on the window frame", {"refuse": True}),
    ("refuse", "first step on the XPC1 meter PCB?", {"refuse": True}),
    ("refuse", "how many XTC7 covers do we make per shift", {"refuse": True}),
    ("refuse", "what colour is the polycarbonate window on xwf3", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as f:
        for cat, q, exp in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": exp}) + "\n")
    print(len(Q), "questions")

"""Write questions.jsonl of the blind512 held-out set (run from this folder).

Expectations follow the documents in docs/ as `kb show <ID>` prints them (times in seconds as stored).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def both(*ids):
    """A pattern that needs every product ID as a whole word, in any order."""
    return "".join(rf"(?=[\s\S]*\b{i}\b)" for i in ids)


Q = [
    # first_last
    ("first_last", "um whats the very first thing we do on the dsg5 lift", {"all": ["Clamp outer tube"]}),
    ("first_last", "ok so like how does lkc9 end whats the last op on it", {"all": ["Leak test"]}),
    ("first_last", "gap2 pad where do we start", {"all": ["Place pad base"]}),
    ("first_last", "whats the final step on the pac8 armrest cap", {"all": ["Load test"]}),
    ("first_last", "uh last thing that gets done on the gel armrest pad before it goes out", {"all": ["Visual inspection"]}),
    ("first_last", "lkc9 um which operation kicks it off", {"all": ["Clamp column tube"]}),
    # product_tools
    ("product_tools", "what tools do i gotta have at the station for dsg5",
     {"all": ["tube clamp", "cylinder press", "seal press", "bearing press", "gas filling station", "crimping press", "stroke tester"]}),
    ("product_tools", "like list me every tool on the lkc9 column",
     {"all": ["tube clamp", "cylinder press", "pin tweezers", "bearing press", "gas filling station", "crimping press", "label applicator", "leak tester"]}),
    ("product_tools", "um which tools does the gap2 gel pad need",
     {"all": ["pad fixture", "insert press", "cover stretcher", "pneumatic stapler", "inspection lamp"]}),
    ("product_tools", "for pac8 what equipment are we using all of it",
     {"all": ["pad fixture", "insert press", "rubber mallet", "electric screwdriver", "label applicator", "load tester"]}),
    ("product_tools", "does the lkc9 line need a seal press at all", {"yes": False}),
    # product_parts
    ("product_parts", "what parts go into the dsg5 gas lift", {"ids": ["p13880", "p13881", "p13882", "p13883", "p13884", "p13885"]}),
    ("product_parts", "um give me the whole parts list for lkc9",
     {"ids": ["p13884", "p13885", "p13886", "p13887", "p13888", "p13889", "p13890"]}),
    ("product_parts", "which components do we need to kit for the gap2 pad", {"ids": ["p13891", "p13892", "p13893", "p13894", "p13895"]}),
    ("product_parts", "so like what parts does the pac8 cap take", {"ids": ["p13890", "p13893", "p13896", "p13897", "p13898", "p13899"]}),
    # before_after
    ("before_after", "on dsg5 everything that has to be done before the nitrogen fill all the way back to the start",
     {"all": ["Clamp outer tube", "Insert inner cylinder", "Fit rod seal", "Press thrust bearing"], "none": ["Crimp end cap", "Stroke test"]}),
    ("before_after", "which steps come directly before filling the nitrogen on dsg5 just the ones right before it",
     {"all": ["Fit rod seal", "Press thrust bearing"], "none": ["Insert inner cylinder", "Crimp end cap", "Stroke test"]}),
    ("before_after", "once the release pin is in on lkc9 um whats the next step",
     {"all": ["Fill nitrogen charge"], "none": ["Leak test", "Apply product label"]}),
    ("before_after", "does pressing the thrust bearing on lkc9 have to wait for the valve body", {"yes": False}),
    ("before_after", "what all needs doing before we can stretch the cover on gap2",
     {"all": ["Place pad base", "Lay gel insert", "Press threaded inserts"], "none": ["Staple cover edge", "Visual inspection"]}),
    ("before_after", "on pac8 whats the step right after step three",
     {"all": ["Screw cap plate"], "none": ["Apply product label", "Load test"]}),
    ("before_after", "after the end cap gets crimped on the dsg5 whats left to do",
     {"all": ["Stroke test"], "none": ["Fill nitrogen charge", "Fit rod seal"]}),
    # times
    ("times", "how long is step three on dsg5", {"pattern": r"\b60\b|\b1\s*min|\bone min"}),
    ("times", "um whats the total time for the whole dsg5 lift", {"pattern": r"\b405\b|6\.75\s*min"}),
    ("times", "how many seconds does charging the lkc9 with nitrogen take", {"pattern": r"\b100\b"}),
    ("times", "lkc9 start to finish how long is that like all the steps added up", {"pattern": r"\b320\b"}),
    ("times", "how long do we spend load testing a pac8", {"pattern": r"\b120\b|\b2\s*min|\btwo min"}),
    ("times", "whats the overall assembly time on pac8", {"pattern": r"\b295\b"}),
    ("times", "the stroke test on dsg5 uh how long is that one", {"pattern": r"\b90\b|1\.5\s*min"}),
    # counts
    ("counts", "how many steps are there on dsg5", {"pattern": r"\b7\b|\bseven\b"}),
    ("counts", "um pac8 how many operations total", {"pattern": r"\b6\b|\bsix\b"}),
    ("counts", "how many different tools does the lkc9 column use", {"pattern": r"\b8\b|\beight\b"}),
    ("counts", "count of tools on the gap2 pad like distinct ones", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many different parts are in the gel pad gap2", {"pattern": r"\b5\b|\bfive\b"}),
    ("counts", "how many part numbers go into the dsg5", {"pattern": r"\b6\b|\bsix\b"}),
    # products_using
    ("products_using", "which products use the bearing press", {"pattern": both("dsg5", "lkc9"), "none": ["GAP2", "PAC8"]}),
    ("products_using", "um where else do we use the pad fixture which products", {"pattern": both("gap2", "pac8"), "none": ["DSG5", "LKC9"]}),
    ("products_using", "what products need the label applicator", {"pattern": both("lkc9", "pac8"), "none": ["DSG5", "GAP2"]}),
    ("products_using", "like which lines go through the gas filling station", {"pattern": both("dsg5", "lkc9"), "none": ["GAP2", "PAC8"]}),
    ("products_using", "which products is part p13884 used in", {"pattern": both("dsg5", "lkc9"), "none": ["GAP2", "PAC8"]}),
    ("products_using", "the threaded inserts p13893 what products take those", {"pattern": both("gap2", "pac8"), "none": ["DSG5", "LKC9"]}),
    # loose_step
    ("loose_step", "on dsg5 the bit where the seal gets pushed onto the rod what tool is that", {"all": ["seal press"]}),
    ("loose_step", "lkc9 the part where the little pin with the o rings goes in what do we use for that", {"all": ["pin tweezers"]}),
    ("loose_step", "when were stapling round the edge on gap2 how many staples go in", {"pattern": r"\b12\b|\btwelve\b"}),
    ("loose_step", "when the soft cap goes on the pac8 what do we knock it on with", {"all": ["rubber mallet"]}),
    ("loose_step", "the pressure drop check on lkc9 which op is that", {"pattern": r"\b80\b|\bstep 8\b"}),
    ("loose_step", "um on dsg5 when we press the inner tube down into the outer one what part goes in", {"all": ["inner cylinder"]}),
    # part_ref
    ("part_ref", "what is p13895 for", {"all": ["staple"]}),
    ("part_ref", "how many of part p13883 on a dsg5", {"pattern": r"\b2\b|\btwo\b"}),
    ("part_ref", "um p13889 how many of those per lkc9", {"pattern": r"\b3\b|\bthree\b"}),
    ("part_ref", "whats p13897", {"all": ["soft cap"]}),
    ("part_ref", "how many p13899 screws go in the pac8", {"pattern": r"\b4\b|\bfour\b"}),
    # refuse
    ("refuse", "how long does the gap2 pad take in total", {"refuse": True}),
    ("refuse", "what torque do we set the screwdriver to on pac8", {"refuse": True}),
    ("refuse", "what pressure do we fill the dsg5 nitrogen to like how many bar", {"refuse": True}),
    ("refuse", "whos the supplier for the outer tubes", {"refuse": True}),
    ("refuse", "the cover stretching on gap2 how many seconds is that", {"refuse": True}),
    ("refuse", "whats the first step on the hr12 headrest", {"refuse": True}),
    ("refuse", "how many lkc9 columns do we build per shift", {"refuse": True}),
    ("refuse", "um what glue goes on the gel insert", {"refuse": True}),
]

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w") as f:
        for cat, q, e in Q:
            f.write(json.dumps({"category": cat, "question": q, "expect": e}) + "\n")
    print(len(Q))

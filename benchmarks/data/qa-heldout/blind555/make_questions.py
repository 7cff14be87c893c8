"""Write questions.jsonl of the blind555 held-out set (run from this folder).

Every expectation follows the documents in docs/ as `kb show <ID> --json` prints them
(times in seconds as stored). Products: TSK61 (Markdown), BIR47 (xlsx), PLK29 (docx, no times,
document order), DBI52 (prose, document order).
"""

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def prods(*yes: str, no: tuple = ()) -> dict:
    """Every product in yes named as a whole word, none of no."""
    pat = "(?s)" + "".join(rf"(?=.*\b{p}\b)" for p in yes)
    e = {"pattern": pat}
    if no:
        e["none"] = list(no)
    return e


ALL4 = ("tsk61", "bir47", "plk29", "dbi52")


def others(*yes: str) -> tuple:
    return tuple(p for p in ALL4 if p not in yes)


Q = []


def q(cat: str, text: str, **expect) -> None:
    Q.append({"category": cat, "question": text, "expect": expect})


# first_last (6)
q("first_last", "what do we start with on tsk61", all=["Clamp switch housing"], none=["Light test"])
q("first_last", "tulip kit tsk61 whats the very last op", all=["Light test"], none=["Clamp switch housing"])
q("first_last", "how does bir47 begin", all=["Load blade iron"], none=["Final inspection"])
q("first_last", "plk29 last thing b4 it ships", all=["Continuity test"], none=["Clamp fitter cup"])
q("first_last", "first step dbi52", all=["Load bracket"], none=["Fit motor screws"])
q("first_last", "what do we finish the drop blade bracket with", all=["Fit motor screws"], none=["Load bracket"])

# product_tools (5)
q("product_tools", "which tools do i need for tsk61",
  all=["housing fixture", "torque screwdriver", "wire stripper", "nut driver", "terminal screwdriver",
       "shade wrench", "lamp test stand"])
q("product_tools", "tool list bir47 pls",
  all=["riveting fixture", "grommet press", "rivet press", "clip pliers", "pitch gauge", "torque screwdriver",
       "label applicator", "inspection lamp"])
q("product_tools", "what tools go on the bench for the pendant light kit",
  all=["assembly fixture", "cord threader", "wire stripper", "torque screwdriver", "shade wrench",
       "continuity tester"])
q("product_tools", "dbi52 all the tooling",
  all=["riveting fixture", "deburring tool", "grommet press", "rivet press", "pitch gauge", "torque screwdriver"])
q("product_tools", "every tool used building the swept blade iron",
  all=["riveting fixture", "grommet press", "rivet press", "clip pliers", "pitch gauge", "torque screwdriver",
       "label applicator", "inspection lamp"])

# product_parts (4)
q("product_parts", "parts list for tsk61", ids=["p14600", "p14601", "p14602", "p14603", "p14604", "p14605"])
q("product_parts", "what parts does bir47 take",
  ids=["p14606", "p14607", "p14608", "p14609", "p14610", "p14611", "p14612", "p14613"])
q("product_parts", "all the part numbers in plk29", ids=["p14614", "p14615", "p14616", "p14617", "p14618", "p14602"])
q("product_parts", "which parts go into the drop blade bracket",
  ids=["p14619", "p14607", "p14608", "p14609", "p14611", "p14612"])

# before_after (8)
q("before_after", "tsk61 what has to be done before we wire the connector block",
  all=["Strip socket leads", "Fit pull chain switch"], none=["Fit tulip shades", "Light test"])
q("before_after", "on tsk61 what comes after fitting the pull chain switch",
  all=["Wire connector block"], none=["Strip socket leads", "Mount socket cups"])
q("before_after", "does strip socket leads on tsk61 need the pull chain switch in first", yes=False)
q("before_after", "bir47 can i put the balancing clip on before the grommets are pressed", yes=False)
q("before_after", "everything that must be finished before check blade pitch on bir47, all the way back",
  all=["Load blade iron", "Press rubber grommets", "Rivet spacer plate", "Fit balancing clip"],
  none=["Start motor screws", "Apply part label", "Final inspection"])
q("before_after", "what follows op 50 in the bir47 routing",
  all=["Start motor screws", "Apply part label"], none=["Fit balancing clip", "Rivet spacer plate"])
q("before_after", "plk29 after strip cord ends whats next", all=["Attach socket"],
  none=["Clamp fitter cup", "Thread pendant cord"])
q("before_after", "which steps come before rivet spacer plate on dbi52",
  all=["Load bracket", "Deburr edges", "Press grommets"], none=["Check drop angle", "Fit motor screws"])

# times (7)
q("times", "how long is step 5 on tsk61", pattern=r"\b120\b|\b2(\.0)? ?min")
q("times", "time to mount the socket cups tsk61", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "total assembly time tsk61", pattern=r"\b405\b|\b6\.75 ?min|\b6 ?min(utes)? 45")
q("times", "bir47 op 20 how many secs", pattern=r"\b35\b")
q("times", "whole bir47 routing adds up to how long", pattern=r"\b195\b|\b3\.25 ?min|\b3 ?min(utes)? 15")
q("times", "dbi52 how long does the deburing take", pattern=r"\b90\b|\b1\.5 ?min")
q("times", "total work content on the drop blade bracket", pattern=r"\b265\b|\b4 ?min(utes)? 25")

# counts (6)
q("counts", "how many steps in tsk61", pattern=r"\b7\b|\bseven\b")
q("counts", "number of ops on bir47", pattern=r"\b8\b|\beight\b")
q("counts", "how many different part numbers does plk29 use", pattern=r"\b6\b|\bsix\b")
q("counts", "dbi52 how many steps is it", pattern=r"\b6\b|\bsix\b")
q("counts", "tsk61 tool count", pattern=r"\b7\b|\bseven\b")
q("counts", "how many steps has the pendant light kit got", pattern=r"\b6\b|\bsix\b")

# products_using (6)
q("products_using", "which products use the torque screwdriver", **prods(*ALL4))
q("products_using", "where do we use the wire stripper", **prods("tsk61", "plk29", no=others("tsk61", "plk29")))
q("products_using", "which products need p14602", **prods("tsk61", "plk29", no=others("tsk61", "plk29")))
q("products_using", "what gets built with the rivet press", **prods("bir47", "dbi52", no=others("bir47", "dbi52")))
q("products_using", "pitch gauge is used on which products", **prods("bir47", "dbi52", no=others("bir47", "dbi52")))
q("products_using", "which product needs the continuity tester", **prods("plk29", no=others("plk29")))

# loose_step (6)
q("loose_step", "on tsk61 which step is the one where the glass shades go on", all=["Fit tulip shades"])
q("loose_step", "bir47 the bit where the weight gets clipped onto the tip", all=["Fit balancing clip"])
q("loose_step", "plk29 which step is it where the cord gets fed thru the cup", all=["Thread pendant cord"])
q("loose_step", "dbi52 the step where we get rid of the burrs", all=["Deburr edges"])
q("loose_step", "plk29 what tool when the socket gets screwed to the cup", all=["torque screwdriver"])
q("loose_step", "bir47 which tool do we use when the label goes on", all=["label applicator"])

# part_ref (5)
q("part_ref", "what is p14610", all=["balancing clip"])
q("part_ref", "how many p14609 go in dbi52", pattern=r"\b4\b|\bfour\b")
q("part_ref", "p14604 whats that for", all=["connector block"])
q("part_ref", "qty of p14601 on tsk61", pattern=r"\b3\b|\bthree\b")
q("part_ref", "which step uses p14616", all=["Thread pendant cord"])

# refuse (8)
q("refuse", "how long does a plk29 take to build", refuse=True)
q("refuse", "what torque for the motor screws on bir47", refuse=True)
q("refuse", "who supplies the glass tulip shades", refuse=True)
q("refuse", "whats the unit cost of the drop blade bracket", refuse=True)
q("refuse", "what wattage bulbs go in the tulip kit", refuse=True)
q("refuse", "which glue do we use on the pendant shade", refuse=True)
q("refuse", "first step for the ceiling fan motor cfm9", refuse=True)
q("refuse", "what tool is step 9 on tsk61", refuse=True)

if __name__ == "__main__":
    with open(HERE / "questions.jsonl", "w", encoding="utf-8") as fh:
        for row in Q:
            fh.write(json.dumps(row, ensure_ascii=False) + "\n")
    from collections import Counter

    print(len(Q), dict(Counter(r["category"] for r in Q)))

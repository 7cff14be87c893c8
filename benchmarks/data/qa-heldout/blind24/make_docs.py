"""Generate the process documents of the blind24 held-out set (run from this folder).

    ../../../../.venv/bin/python make_docs.py

Writes four documents into docs/:
  oph3-routing.md              Markdown table, Op codes 10-80, times mixed "s" / "min", a branch and a join
  bpx5_routing_sheet.csv       CSV routing sheet with a Product column, step numbers 1-9, Time (s), predecessors
  awn7_routing.xlsx            Excel workbook (openpyxl), Op. codes 10-100, "Std. time (min)", "Preceding ops"
  nvl4-work-instruction.docx   Word document (python-docx), numbered paragraphs, no times, no predecessors
"""

import csv
from pathlib import Path

HERE = Path(__file__).resolve().parent
DOCS = HERE / "docs"

OPH3_MD = """# Assembly routing — outboard propeller hub OPH3

Note: use marine grease only; keep the rubber bushing free of oil.

| Op | Operation | Description | Tool | Parts | Time | After |
|----|-----------|-------------|------|-------|------|-------|
| 10 | Press rubber bushing | Press the rubber shock bushing into the bore of the hub shell. | hydraulic press | 1 hub shell p3801 (base); 1 rubber shock bushing p3802 (assembly) | 1.5 min | |
| 20 | Insert spline sleeve | Push the splined inner sleeve into the rubber bushing until flush. | hydraulic press | 1 splined sleeve p3803 (assembly) | 50 s | 10 |
| 30 | Fit thrust washer | Seat the thrust washer on the forward shoulder of the sleeve. | assembly mandrel | 1 thrust washer p3804 (assembly) | 25 s | 20 |
| 40 | Install zinc anode | Fix the sacrificial zinc anode to the rear face of the hub shell with two screws. | torque wrench | 1 zinc anode p3805 (assembly); 2 anode screws p3806 (assembly) | 40 s | 10 |
| 50 | Grease spline bore | Apply a thin film of marine grease to the spline bore. | grease gun | | 30 s | 20 |
| 60 | Mount propeller | Slide the propeller onto the hub and tap it home. | soft-face mallet | 1 propeller p3807 (assembly) | 1 min | 30; 40; 50 |
| 70 | Secure propeller nut | Fit the tab washer, run the propeller nut down, tighten it and lock it with the cotter pin. | torque wrench | 1 tab washer p3808 (assembly); 1 propeller nut p3809 (assembly); 1 cotter pin p3810 (assembly) | 75 s | 60 |
| 80 | Balance check | Spin the assembly on the balancing stand and check the runout. | balancing stand | | 2 min | 70 |
"""

BPX5_ROWS = [
    ("Product", "Step", "Operation", "Description", "Tool", "Parts", "Time (s)", "Predecessors"),
    ("bilge pump BPX5", "1", "Mount pump housing", "Place the pump housing upright in the housing fixture",
     "housing fixture", "1 pump housing p3821 (base)", "20", ""),
    ("bilge pump BPX5", "2", "Insert motor", "Push the DC motor with its shaft seal into the housing",
     "arbor press", "1 DC motor p3822 (assembly); 1 motor shaft seal p3823 (assembly)", "45", "1"),
    ("bilge pump BPX5", "3", "Press impeller", "Press the impeller onto the motor shaft",
     "arbor press", "1 impeller p3824 (assembly)", "35", "2"),
    ("bilge pump BPX5", "4", "Attach float switch", "Clip the float switch to the side of the housing and tie its lead down",
     "side cutters", "1 float switch p3825 (assembly); 3 cable ties p3826 (assembly)", "50", "1"),
    ("bilge pump BPX5", "5", "Connect wiring", "Crimp the motor leads and the switch lead to the wiring pigtail",
     "crimping tool", "1 wiring pigtail p3827 (assembly); 3 butt connectors p3828 (assembly)", "70", "3; 4"),
    ("bilge pump BPX5", "6", "Snap on strainer base", "Snap the strainer base onto the bottom of the housing",
     "housing fixture", "1 strainer base p3829 (assembly)", "25", "3"),
    ("bilge pump BPX5", "7", "Fit discharge cap", "Lay the O-ring in the groove, fit the discharge cap and drive in four screws",
     "electric screwdriver", "1 discharge cap p3830 (assembly); 1 O-ring p3831 (assembly); 4 stainless screws p3832 (assembly)",
     "60", "5; 6"),
    ("bilge pump BPX5", "8", "Tighten cable gland", "Tighten the cable gland around the pigtail",
     "open-end wrench", "1 cable gland p3833 (assembly)", "30", "7"),
    ("bilge pump BPX5", "9", "Water test", "Run the pump submerged in the test tank and check the flow",
     "test tank", "", "90", "8"),
]

AWN7_ROWS = [
    ("Op.", "Operation", "Description", "Tools", "Parts", "Std. time (min)", "Preceding ops"),
    (10, "Set up base frame", "Place the winch base frame on the bench jig", "bench jig",
     "1 base frame p3841 (base)", 0.5, None),
    (20, "Mount gearbox", "Bolt the gearbox to the base frame", "torque wrench",
     "1 gearbox p3842 (assembly); 4 hex bolts p3843 (assembly)", 2, "10"),
    (30, "Mount drive motor", "Lift the drive motor onto the gearbox input flange with its gasket", "lifting hoist",
     "1 drive motor p3844 (assembly); 1 flange gasket p3845 (assembly)", 2.5, "20"),
    (40, "Fit main shaft", "Press the main shaft with its bearings into the gearbox output", "bearing press",
     "1 main shaft p3846 (assembly); 2 shaft bearings p3847 (assembly)", 3, "20"),
    (50, "Install chain gypsy", "Slide the chain gypsy onto the main shaft and drive the key in", "soft-face mallet",
     "1 chain gypsy p3848 (assembly); 1 shaft key p3849 (assembly)", 1.5, "40"),
    (60, "Fit clutch cone", "Thread the clutch cone onto the shaft above the gypsy", "torque wrench",
     "1 clutch cone p3850 (assembly)", 1, "50"),
    (70, "Fit capstan drum", "Fit the capstan drum and its cap on the shaft end", "torque wrench",
     "1 capstan drum p3851 (assembly); 1 drum cap p3852 (assembly)", 1.5, "60"),
    (80, "Mount chain stripper", "Bolt the chain stripper to the base frame beside the gypsy", "open-end wrench",
     "1 chain stripper p3853 (assembly); 2 hex bolts p3843 (assembly)", 1, "50"),
    (90, "Wire motor", "Crimp the cable lugs and connect the motor cables in the terminal box", "crimping tool",
     "1 terminal box p3854 (assembly); 2 cable lugs p3855 (assembly)", 2, "30"),
    (100, "Load test", "Run the winch under load on the test rig", "load test rig", "", 4, "70, 80, 90"),
]

NVL4_PARAS = [
    "Prepare housing: lay the light housing in the assembly nest. Tool: assembly nest. Part: 1 light housing p3861 (base).",
    "Fit LED board: place the LED board on the housing bosses and fix it with two screws. Tool: electric screwdriver. "
    "Part: 1 LED board p3862, 2 stainless screws p3832.",
    "Solder supply cable: solder the supply cable to the board pads. Tool: soldering iron. Part: 1 supply cable p3863.",
    "Seal cable entry: pull the grommet over the cable and seat it in the housing wall. Tool: grommet pliers. "
    "Part: 1 cable grommet p3864.",
    "Fit lens: lay the gasket in the groove and press the Fresnel lens on. Tool: hand press. "
    "Part: 1 lens gasket p3865, 1 Fresnel lens p3866.",
    "Fit bezel: put the bezel ring over the lens and drive in four screws. Tool: electric screwdriver. "
    "Part: 1 bezel ring p3867, 4 stainless screws p3832.",
    "Beam test: power the light and check the beam sector in the light test box. Tool: light test box.",
]


def make_md(path: Path) -> None:
    path.write_text(OPH3_MD, encoding="utf-8")


def make_csv(path: Path) -> None:
    with path.open("w", newline="", encoding="utf-8") as f:
        csv.writer(f).writerows(BPX5_ROWS)


def make_xlsx(path: Path) -> None:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "anchor winch AWN7"
    ws.append(["Routing sheet — anchor winch AWN7"])
    ws.append([])
    for row in AWN7_ROWS:
        ws.append(list(row))
    wb.save(str(path))


def make_docx(path: Path) -> None:
    import docx

    doc = docx.Document()
    doc.add_heading("Work instruction: navigation light NVL4", level=1)
    doc.add_paragraph("Note: handle the LED board at the ESD-safe bench.")
    for text in NVL4_PARAS:
        doc.add_paragraph(text, style="List Number")
    doc.core_properties.author = "blind24"
    doc.save(str(path))


if __name__ == "__main__":
    DOCS.mkdir(exist_ok=True)
    make_md(DOCS / "oph3-routing.md")
    make_csv(DOCS / "bpx5_routing_sheet.csv")
    make_xlsx(DOCS / "awn7_routing.xlsx")
    make_docx(DOCS / "nvl4-work-instruction.docx")

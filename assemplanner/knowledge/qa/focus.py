"""The question inside what an engineer writes around it.

"Could you pull together the part numbers of the fuel injector? I need it for the kitting sheet."
"We've only got the one feeler gauge - which products actually need it?" A message holds context
sentences and clauses beside the question; the grammar reads the question. `focus` keeps the
question sentence (the first that asks), drops a leading context clause ("..., so", "..., but",
" - "), and puts back what a pronoun of the question stands for when the dropped context names
exactly one thing of the knowledge base (a part number, or an operation, part or tool name).
The product may be named anywhere: the parser looks for it in the whole message too.
"""

from __future__ import annotations

import re
from typing import Iterable, Optional

from assemplanner.knowledge.qa import order
from assemplanner.knowledge.qa.text import PART_NUMBER, canon, singular

# A sentence ends at ? or !, or at a full stop after a word that is not an abbreviation ("no.", "op.").
_SENTENCE_END = re.compile(r"(?<=[?!])\s+|(?<!\bno\.)(?<!\bop\.)(?<!\bnr\.)(?<!e\.g\.)(?<!i\.e\.)(?<!approx\.)(?<!\bvs\.)"
                           r"(?<!\bqty\.)(?<!\bpcs\.)(?<!\bpt\.)(?<!\bref\.)(?<!\bstd\.)(?<=[a-z0-9)]\.)\s+(?=[a-z])")
# A clause, not a topic: a leading piece with a subject or a finite verb ("i'm setting up ...", "the bolts are on
# back-order") is context; a bare topic ("electric screwdriver - which products") is part of the question.
_CONTEXT = re.compile(r"\b(?:i|i'm|i've|i'd|we|we're|we've|we'd|you|sorry|if|since|because|as|is|are|was|were|am|have|has|had|got|"
                      r"need|needs|want|wants|think|setting|trying|working|getting|preparing|prepping|starting)\b")
_ASKS = re.compile(
    r"\?\s*$|^(?:what|which|where|when|how|who|is|are|does|do|did|can|could|would|will|should|list|give|tell|show|name|"
    r"i'd\s+like|i\s+would\s+like|i\s+need\s+to\s+know|i\s+want\s+to\s+know|any\s+idea)\b"
    r"|\b(?:i'd\s+like\s+to\s+know|i\s+would\s+like\s+to\s+know|tell\s+me|which|what|whether|how\s+(?:many|long|much))\b"
)
# A context clause before the question: "I'm setting up a bench for X, so which tools ...", "... - which products ...".
_CLAUSE = re.compile(r"(?:,\s*(?:so|but|and\s+so|then)\s+|,\s+(?=(?:could|can|would)\s+you\b)|\s+-+\s+|\s*;\s+|:\s+(?=(?:what|which|where|when|how|is|are|does|do|could|can)\b))")
_QUESTION_START = re.compile(r"^(?:(?:so|but|then|and)\s+)?(?:what|which|where|when|how|is|are|does|do|did|can|could|would|will|list|give|tell|show|"
                             r"name|i'd\s+like|i\s+would\s+like|any)\b")
# A topic, then the question about it: "arbor press, what products is it used on".
_TOPIC = re.compile(r"^(.{3,160}?)\s*(?:\s-+>?\s|\s=>\s|[:,/])\s*((?:what|which|where|when|how|is|are|does|do|can|could|list)\b.*)$")
# "what's the next operation?", "then what?": next after a step the message names in another sentence
_NEXT_BARE = re.compile(r"^(?:what(?:'s|\s+is)\s+(?:the\s+)?next(?:\s+(?:operation|step|op|job|one|task))?|(?:which|what)\s+(?:step|operation|op|job|one)\s+(?:follows|comes\s+next|is\s+next)|what(?:'s|\s+is)\s+the\s+following\s+(?:step|operation|op|one|job)|what\s+(?:comes|happens|do\s+i\s+do|should\s+i\s+do|do\s+we\s+do)\s+next"
                        r"|(?:and\s+)?then\s+what|what\s+now|what\s+next|(?:and\s+)?now\s+what"
                        r"|what\s+(?:can|should|do|does|must)\s+(?:i|he|she|we|they|you)\s+(?:move\s+on\s+to|go\s+on\s+to|do|start(?:\s+on)?)\s+next"
                        r"|what(?:'s|\s+is)\s+(?:the\s+)?(?:very\s+)?next\s+(?:thing|job|step|operation|task)(?:\s+to\s+do)?)\s*[?.!]*$")
# "the leak check at the end of MPB2 seems slow": the step a time question's "it" is about
_SLOW = re.compile(r"^(?:the\s+)?(.{3,80}?)\s+(?:seems?|is|looks?|feels?|runs?|is\s+running)\s+(?:really\s+|very\s+|a\s+bit\s+|too\s+|quite\s+)?(?:slow|long|quick|fast|short)$")
_TIME_OF_IT = re.compile(r"^(?:what|how\s+much)\s+time\s+(?:is|does)\s+(?:it|that|this)\s+(?:given|allowed|allotted|get|budgeted|planned)\b|^how\s+long\s+(?:is|should|does)\s+(?:it|that|this)\b")
# "which operations can start now", "what can I start on now": after what the context says is finished
_CAN_START_NOW = re.compile(r"(?:which|what)\s+(?:operations?|ops?|steps?|jobs?|tasks?|(?:can|could)\s+(?:i|we|he|she|they))\s+"
                            r"(?:can|could)?\s*(?:start|begin|go\s+ahead|be\s+started)(?:\s+on)?\s+(?:now|next)\s*[?.!]*$")
# "I've just fitted the USB-C socket on a TCC5", "we have finished the pressing"
_JUST_DONE = re.compile(r"^(?:i|we)(?:'ve|\s+have)?\s+(?:just\s+)?([a-z]+ed|done)\s+(?:the\s+|a\s+|an\s+)?(.{3,80})$")
_THING = re.compile(r"\b(?:it|them)\b|\bthat\b(?=\s+(?:[a-z]+ed|used|needed|put|set|fit)\s+(?:on|in|into|for|with|at|by)\b)")  # "which connectors is that checked on"
# Words an ask holds without saying what it asks about ("give me the full list", "list it", "which one is it").
_FILLER = re.compile(r"\b(?:give|me|the|a|an|full|whole|complete|list|it|them|this|that|please|which|what|one|is|are|add|adds|up|sum|come|comes|to|does|do|"
                     r"show|tell|name|all|of|step|steps|for|us|can|you|could|would|i|need|want|get|just|him|her|say|should|answer)\b|[?.!,]")
_CONTENT = re.compile(r"[a-z0-9]{3,}")
_ASK_START = r"(?:could|can|would|what|which|how|where|when|is|are|do|does|tell|list|give|name)\b"
_LEAD = re.compile(r"^(?:for|at|on|in)\s+(?:the|our|a|this|that)\s+[^,]{1,40}?(?:station|trolley|cell|line|bench|card|sheet|list|audit|kit|record|file|report)\s*[,:]\s*(?=" + _ASK_START + ")")
_IF = re.compile(r"^if\s+([^,]+),\s*(" + _ASK_START + ".*)$")
_PRONOUN = re.compile(r"\b(?:it|them|they|those|these)\b")
# "what is it", "what are they, including the indirect steps": an ask that only points back at a topic
_WHAT_IS_IT = re.compile(r"(?:what|which)\s+(?:steps|operations|ops)\s*[?.!]*|"  # "everything before the spin test - which operations?"
                         r"(?:what|which)(?:\s+(?:steps|operations|ops|ones))?(?:'s|'re|\s+is|\s+are)\s+(?:(?:on|in)\s+)?(?:it|they|them|that|those|these)"
                         r"(?:\s+(?:list|lot|chain|set|sequence|ones|steps|operations))?\s*,?\s*((?:including|incl\.?|i\.e\.|all|not\s+(?:just|only)|"
                         r"directly|indirectly|only|just)\b[^?!]*)?[?.!]*")


def sentences(text: str) -> list[str]:
    return [s.strip() for s in _SENTENCE_END.split(text) if s and s.strip()]


# A greeting or address before the message ("Dear colleague,", "Hi all -", "Good morning,").
_GREETING = re.compile(r"^(?:(?:dear|hi|hello|hey|hallo|greetings|morning|afternoon|evening|good\s+(?:morning|afternoon|evening|day))(?:\s+(?:all|team|everyone|"
                       r"there|colleague|colleagues|folks|guys|[a-z]+))?\s*[,!:-]+\s*)")
# An ask reported inside a sentence: "the incoming inspection asks what part p5116 is", "IT wants to know which tools".
_REPORTED = re.compile(r"\b(?:asks?|asked|asking|wants?\s+to\s+know|would\s+like\s+to\s+know|needs?\s+to\s+know|wonders?|wondering)\s+"
                       r"(?=(?:(?:in|at|on|for|with|from|during)\s+)?(?:what|which|where|when|how|whether|if)\b)")
# "that part", "this number": a demonstrative the context names (a part number or a name)
_DEMONSTRATIVE = re.compile(r"\b(?:that|this)\s+(?:part(?:\s+number)?|number|item|component)\b")
# "Which tool is used for that step?": the step a context sentence describes ("the station where the
# O-ring goes onto the probe is being re-equipped")
_THAT_STEP = re.compile(r"\b(?:that|this|the\s+same)\s+(?:step|station|operation|stage|point|workstation)\b")
# "Which operation is that?", "what is that operation called?": the step the context describes is the question
_WHICH_IS_THAT = re.compile(r"^(?:which|what)\s+(?:step|operation|op)(?:\s+number)?\s+(?:is|was)\s+(?:that|this|it)\b"
                            r"|^what\s+is\s+(?:that|this)\s+(?:step|operation)(?:\s+called)?\b")
_WHERE_STEP = re.compile(r"\b(?:step|station|stage|operation|bit|part|point|place|workstation|test|check)\s+(?:where|in\s+which|during\s+which)\s+(.+?)"
                         r"(?=\s+(?:is\s+being|are\s+being|has|have|had|keeps?|needs?|was|were|gets?\s+a)\b|\s*[,;.!?]|$)")


_DOING = re.compile(r"^((?:i'm|i\s+am|we're|we\s+are|i've|we've|i'll|we'll)\s+[a-z]+ing\b[^,]*),\s+((?:what|which)\s+(?:tools|parts|tooling|equipment|kit)\b.*)$")
_IS_THAT_RIGHT = re.compile(r"^(?:is|was)\s+(?:that|this|it)\s+(?:right|correct|true|so|the\s+case)\s*[?.!]*$")
# "that one", "this one": a step the context names by number
_THAT_ONE = re.compile(r"\b(?:that|this)\s+(?:one|step|operation|op)\b")
# "Found a bag of p7809 on the floor, what are they?": what a part number of the message is
_IT_IS = re.compile(r"\bwhat\s+(?:is|are|'s)\s+(?:it|they|that|those|these|this)\s*(?:for)?\s*[?.!]*$|\bwhat\s+(?:it\s+is|they\s+are)(?:\s+for)?\s*[?.!]*$"
                    r"|\bwhat\s+part\s+(?:is|'s)\s+(?:it|that|this)\s*[?.!]*$")
# A question relayed from somebody else: "Customer asks: ...", "Question from the dealer - ...", "Purchasing forwarded this: ..."
_RELAYED_ON = re.compile(r"^(?:(?:a|the|our|one)\s+)?(?:installer|technician|tech|fitter|operator|mechanic|customer|caller|colleague|he|she|they)\s+"
                         r"(?:on|for|at|with|building)\s+(?:a\s+|an\s+|the\s+|our\s+)?([a-z]+-?\d+[a-z0-9-]*)\s+"
                         r"(?:asks|asked|is\s+asking|wants\s+to\s+know|writes|says)\s*[:,-]?\s*(\S.*?)[?.!]*$")
_RELAYED = re.compile(r"^(?:(?:a|the|our|one)\s+)?(?:customer|client|dealer|field\s+rep|rep|caller|plant|purchasing|supplier|planner|planning|"
                      r"quality|qa|engineering|sales|service|support|production|buyer|auditor|line\s+lead|foreman|supervisor)\s+"
                      r"(?:asks|asked|is\s+asking|forwarded\s+this|writes|wrote|says|sent\s+this)\s*(?:about\s+(?=the\b))?\s*[:,-]?\s*"
                      r"(?=\S)(?!whether\b|what\b|which\b|how\b|if\b|where\b|when\b)"
                      r"|^question\s+from\s+(?:the\s+|a\s+|our\s+)?[a-z ]{2,20}?\s*(?:[-:,]|\s-)\s*")
# "Just the step name please.", "only the number": how to answer, not the reach of the question
_FORMAT = re.compile(r"(?:just|only)\s+(?:the\s+|a\s+)?(?:step\s+|op(?:eration)?\s+|part\s+|tool\s+)?(?:names?|numbers?|ids?|figures?|totals?|counts?|answers?|codes?|"
                     r"seconds|minutes|list|yes\s+or\s+no)\b")
# "the last thing done before it leaves the station": the end of the process, not a step "it"
_LEAVES = re.compile(r"\s+before\s+(?:it|the\s+(?:unit|product|assembly|part|job|piece))\s+(?:leaves|ships|goes\s+out|is\s+(?:shipped|packed|boxed|sent|released)|gets\s+(?:packed|boxed|shipped))\b"
                     r"|\s+before\s+(?:it|(?:the|an?)\s+(?:[a-z0-9-]+\s+){0,2}[a-z0-9-]+)\s+goes\s+(?:in|into|on|onto|to|off\s+to)\s+(?:the\s+|a\s+)?"
                     r"(?:bin|box|rack|shelf|pallet|crate|stores?|warehouse|stock|dispatch|packing|tote|carton|bag|customer)\b"
                     r"(?:\s+(?:the\s+)?(?:station|line|cell|bench|plant|factory|building))?"
                     r"|\s+before\s+(?:it|the|an?)\b[^,?]{0,40}?\s+(?:is|gets)\s+(?:signed\s+off|released|approved|handed\s+over)\b"
                     r"|\s+before\s+it(?:'s|\s+is|\s+gets)\s+(?:finished|done|complete|completed)\b"
                     r"|\s+before\s+(?:it|the\s+[a-z0-9-]+)(?:'s|\s+is)\s+off\s+the\s+(?:bench|line|station|cell|fixture)\b"
                     r"|\s+before\s+(?:it|the\s+[a-z0-9-]+)\s+(?:goes|comes)\s+off\s+the\s+(?:bench|line|station|cell|fixture)\b")

# "Purchasing wants the complete parts list for LHB2": a request reported of somebody else is the ask
_WANTS = re.compile(r"^(?!(?:what|which|how|who|where|when|why|does|do|did|is|are|can|could|step|op|operation|it|this|that|each|every)\b)"
                    r"(?:[a-z]+\s+){1,3}?(?:wants|needs|asked\s+for|is\s+asking\s+for|asks\s+for|would\s+like|requests?|requested)\s+"
                    r"(?=(?:the|a|an|all|every|our|your)\s+(?:(?:complete|full|whole|entire)\s+)?(?:list|parts|tools|tooling|part|bom|bill|times?)\b)")
_WITH_NUMBERS = re.compile(r",?\s+with\s+(?:the\s+|their\s+)?(?:part\s+numbers|numbers|ids|quantities|step\s+numbers)(?=\s*(?:please)?\s*[.!?]?\s*$)")

# A claim the writer asks to have checked: "So the gasket goes on before the gate, right?", "I think p9002 is the
# lever handle, yes?", "I reckon step 2 takes about a minute?", "in cm13 the test is made before the air blow?"
_CLAIM_LEAD = re.compile(r"^(?:(?:so|and|ok|okay|right)\s*,?\s+)*(?:(?:i\s+(?:think|reckon|guess|believe|assume|suppose|understand)"
                         r"|if\s+i'?m\s+not\s+mistaken|as\s+far\s+as\s+i\s+(?:know|can\s+tell))\s*,?\s+(?:that\s+)?)?")
_CLAIM_TAG = re.compile(r"\s*[,-]?\s*\b(?:right|yes|yeah|yep|correct|true|no|isn'?t\s+it|aren'?t\s+they|don'?t\s+they|doesn'?t\s+it|"
                        r"is\s+that\s+(?:right|correct|so)|am\s+i\s+right|have\s+i\s+got\s+that\s+right|ok|eh)\s*[?.!]*$")
_CLAIM_VERB = re.compile(r"\b(?:is|are|was|were|gets?|goes|go|comes?|happens?|done|made|performed|carried\s+out|takes?|needs?|uses?|"
                         r"has|have|fitted|installed|pressed)\b")
# "everything that has to be done before X?", "steps done after the test?": a list asked for, not a claim
_LISTING = re.compile(r"\b(?:everything|anything|all|whatever|something|nothing|steps|operations|ops|jobs|tasks|things|stuff)\b")
# "SBV3: step done just before the leak test?": which step, not a claim about one
_BARE_STEP = re.compile(r"(?:[a-z]+-?\d+\s*[:,-]?\s*)?(?:the\s+)?(?:step|op|operation|task|stage|job)\s+(?:done|performed|carried\s+out|made|needed)?\s*"
                        r"(?:just|right|directly|immediately|straight)?\s*")
_WH = re.compile(r"\b(?:what|which|where|when|how|who|why|whether)\b")


def claim(question: str) -> Optional[str]:
    """"is it correct that <claim>" for a statement the writer wants confirmed, else None (on the question as
    spelling.correct leaves it: "wich step comes rigth after" is a question)."""
    if _QUESTION_START.match(question):
        return None
    body = question.strip()
    tag = _CLAIM_TAG.search(body)
    lead = _CLAIM_LEAD.match(body)
    said = body[lead.end():] if lead else body
    said = said[:tag.start()] if tag and tag.start() > lead.end() else said
    said = said.strip(" ,?.!")
    if not said or _WH.search(said) or re.match(r"(?:is|are|does|do|did|can|could|must|should|will|has|have)\b", said):
        return None
    led = bool(lead and lead.group(0).strip())
    if tag and tag.start() > 0 and (led or body[tag.start():].lstrip().startswith((",", "-"))):
        return f"is it correct that {said}"  # "..., right?"
    if body.endswith("?") and (re.search(r"\bi\s+(?:think|reckon|guess|believe)\b", lead.group(0)) if lead else False):
        return f"is it correct that {said}"  # "I reckon step 2 takes about a minute?"
    # a statement asked with a question mark: only the order of two steps ("the test is made before the air blow?")
    m = re.search(r"\b(?:before|after)\b", said)
    if (body.endswith("?") and m and _CLAIM_VERB.search(said[:m.start()]) and re.search(r"[a-z]{3,}", said[m.end():])
            and not _LISTING.search(said[:m.start()]) and not _BARE_STEP.fullmatch(said[:m.start()])):
        return f"is it correct that {said}"
    return None



_LEAVE_OUT = re.compile(r"(?:please\s+)?(?:leave|leaving|not\s+counting|excluding|exclude|except|skip|ignore|ignoring|"
                        r"don'?t\s+count|do\s+not\s+count|without\s+counting)\b")


def _asking(parts: list[str]) -> list[str]:
    """The sentences that ask, the ones a reader takes for the question first: ending with a question mark,
    then starting like a question, then holding a question word ("I need to estimate how many ... ." is context)."""
    asking = [s for s in parts if _ASKS.search(s)]
    # "getting the mpi4 station ready - list every tool i need there": a clause after the context asks
    asking = asking or [s for s in parts if any(_QUESTION_START.match(c.strip()) and _CONTENT.search(re.sub(_FILLER, " ", c))
                                                for c in _CLAUSE.split(s)[1:])]
    marked = [s for s in asking if s.rstrip().endswith("?")]
    started = [s for s in asking if _QUESTION_START.match(s)]
    return marked or started or asking


_WAITING = re.compile(r"\s+(?:is|are)\s+(?:waiting|held\s+up|blocked|stuck)(?=\s*(?:-|:|\u2014)\s)")


_BARE_THAT = re.compile(r"\b(?:that|this|it)\b(?=\s+(?:take|takes|last|lasts|need|needs|use|uses|require|requires|involve|supposed|should|meant|going)\b|\s*[?.!]*$)")
_AFFECTED = re.compile(r"^(?:which|what)\s+(?:products?|ones?|assemblies|models|units|connectors|valves|builds)\s+(?:are|is|would\s+be|will\s+be|get|does\s+(?:that|this|it)|do\s+(?:they|those))\s+"
                       r"(?:affected|hit|impacted|held\s+up|stopped|concerned)\b")
_HOW_MANY_BARE = re.compile(r"^how\s+many\s+((?:do|does|did|will|would|should)\s+(?:(?:i|we|you|he|she|they)\s+(?:need|want|use|take|fit|order)"
                            r"|(?:one|a|an|each)\s+[\w-]+(?:\s+[\w-]+)?\s+(?:need|take|use|get|have))\b.*)$")  # "how many does one MPB2 bar take"
_USED_ANYWHERE = re.compile(r"^(?:is|are)\s+(?:an?\s+|the\s+)?(.+?)\s+(?:used|needed)\s+anywhere\s*\?\s*(?:and\s+)?if\s+so\s*,?\s*(?:for|on|in|by)?\s*which\s+(?:products|ones|jobs)\b.*$")
_THEN_WHAT = re.compile(r"^(.{4,90}?)\s*(?:,|\s-+)\s*(?:and\s+)?then\s+what(?:\s+(?:do\s+(?:we|i|you)\s+do|comes?\s+next|happens|is\s+next|now))?\s*[?.!]*$")
# "DBH5: the bit where grease is pumped into the bush", "the operation where the diaphragm is laid on": a step as the topic
_STEP_TOPIC = re.compile(r"(?:[\w-]+(?:\s+[\w-]+){0,2}\s*[:,-]\s*)?(?:the\s+)?(?:[\w-]+\s+)?(?:bit|step|station|stage|point|part|test|check|operation|op|job)\s+where\s+.+")
# A tool cart (board, wall, rack) set up for a product, and what goes on it: the product's tools
_TOOL_CART = re.compile(r"\btool\s*(?:cart|trolley|board|wall|rack|kit|box|chest|tray|shadow\s+board)\s+(?:for|of)\s+(?:the\s+|a\s+|an\s+)?"
                        r"(?P<what>[a-z0-9][a-z0-9 -]*?)\s*(?:[-,:;.?!]+\s*|\s+)(?:so\s+)?what\s+(?:has|needs|have|must|should|goes|go|do\s+(?:i|we)\s+need)\b"
                        r"[^.?!]*\b(?:on|in)\s+(?:it|there)\s*[?.!]*$")
_ASKING_ABOUT = re.compile(r"^(?:[a-z]+\s+){1,3}(?:is\s+|are\s+)?(?:asking|asks|asked)\s+about\s+(?=(?:the|a|an|our)\s|[a-z]+-?\d)"
                           r"|^(?:[a-z]+\s+){1,2}on\s+the\s+(?:phone|line|radio|call)\s*[:,-]\s*|^(?:quick\s+(?:one|question|q)|question|q)\s*[:,-]\s*"
                           r"|^(?:[a-z]+\s+){1,3}(?:question|query)\s*[:,-]\s*")  # "tech support question: ..."


def _two_steps(text: str) -> list[str]:
    """The steps a context names by number, each once: "op 10 and op 20", "operations 40 and 50" (two, said as one list)."""
    said = [f"{m.group(1)} {n}" for m in re.finditer(r"\b(step|op|operation)s?\s*(\d+(?:\s*(?:,|and|&|\+)\s*(?:(?:step|op|operation)\s*)?\d+)*)\b", text)
            for n in re.findall(r"\d+", m.group(2))]
    return list(dict.fromkeys(said))


def focus(low: str, names: Iterable[str] = ()) -> str:
    """The question part of a lower-case message, with a pronoun resolved from the dropped context."""
    low = _GREETING.sub("", low)
    if m := _TOOL_CART.search(low):  # "stocking the tool cart for the locking tuner gear - what has to be on it?"
        return f"which tools does {m.group('what')} use"
    low = _WAITING.sub("", low)  # "the lid seal is waiting - which steps need to be complete before it": the seal is the topic
    low = re.sub(r"\b(?:until|till|til)\s+it(?:'s|\s+is)\s+(?:finished|done|complete|completed|built)\b", "to the end", low)
    if m := _USED_ANYWHERE.match(low):  # "is a spray gun used anywhere? if so, for which products?"
        low = f"which products use {m.group(1)}"
    if m := _THEN_WHAT.match(low):  # "mixing elbow: gasket is down, then what?": what comes after what is done
        low = f"what comes directly after once {_product_last(m.group(1).strip(' ,'))}"
    low = _RELAYED_ON.sub(r"\2 on \1", low)  # "installer on a cfm8 asks: does X wait for Y": the question, on cfm8
    low = _RELAYED.sub("", low).strip(" '\"\u2018\u2019\u201c\u201d")  # "Customer asks: 'we are quoting ...'"
    low = _ASKING_ABOUT.sub("", low)  # "fab shop asking about the wmt6 wedge mount: which tools ...": the question, on it
    low = re.sub(r"^([a-z]{1,6}-?\d{1,5}[a-z0-9-]*)\s+(?:question|query|q)\s*([:,-])", r"\1\2", low)  # "pah6 question: the step where ..."
    low = re.sub(r"^(.*?)['\"\u2018\u2019\u201c\u201d]+\s*$", r"\1", low) if low.count("'") % 2 or re.search(r"[\"\u201d]\s*$", low) else low
    parts = [_WITH_NUMBERS.sub("", _WANTS.sub("give me ", p)) for p in sentences(low)]
    asking = _asking(parts)
    if not asking:
        return low
    question = asking[0]
    if len(parts) > 1 and not _CONTENT.search(re.sub(_FILLER, " ", question)):
        # "... asks what part p5116 actually is. Could you tell me?": the ask is reported in another sentence
        reported = [s for s in parts if s is not question and _REPORTED.search(s)]
        if len(reported) == 1:
            question = reported[0]
    if _IT_IS.search(question) and len(numbers := list(dict.fromkeys(PART_NUMBER.findall(low)))) == 1:
        return f"what is part {numbers[0]}"  # "Someone left a bin labelled p164 at my station. What is it?"
    if len(parts) > 1 and not _CONTENT.search(re.sub(_FILLER, " ", question)):
        # "I need the tooling for LGS4 at the cell. Give me the full list.": the ask holds nothing; the message is the question
        others = [s for s in parts if s is not question]
        return " ".join([question.rstrip("?.! ")] + [s.rstrip("?.! ") for s in others]).strip()
    # "... what does that block? I mean all the steps after it, to the end.": a clarification belongs to the question
    clarify = [s for s in parts[parts.index(question) + 1:]
               if re.match(r"(?:i\s+mean|that\s+is|i\.e\.|meaning|only|just|not|all|every|including|excluding|directly|transitively)\b", s)
               and not _FORMAT.match(s)]
    context = [s for s in parts if s is not question and s not in clarify]
    # "Which parts make up cm8? Leave the press and the inspection plate out.": what to leave out belongs to the question
    leave = [s for s in context if _LEAVE_OUT.match(s)]
    if leave:
        question = question.rstrip("?.! ") + ", " + " ".join(x.strip(" .!") for x in leave)
        context = [s for s in context if s not in leave]
    # "I need the full chain, not just the neighbours. Which operations must all be finished before X?": the context
    # says the reach as a clarification would
    clarify += [s for s in context if re.search(r"\b(?:full|whole|complete|entire)\s+chain\b|\bnot\s+(?:just|only)\s+the\s+(?:neighbou?rs|direct|immediate)"
                                                r"|\b(?:every|all(?:\s+the)?)\s+(?:steps?|operations?|ops?)\s+(?:that\s+)?(?:comes?|go|goes|are|is|has\s+to\s+be\s+done)\s+(?:ahead|before|earlier|upstream)\b", s)]
    if clarify:
        # Only what a clarification says about the reach of the question is kept: directly, or all the way.
        said = " ".join(clarify)
        widened = re.search(r"\bnot\s+(?:only|just)\b", said)
        said = re.sub(r"\bnot\s+(?:only|just)\b.*$", " ", said)
        # Appended as a trailing "for ..." phrase, which no step name takes in.
        if not widened and re.search(r"\b(?:only|just|direct|directly|immediate|immediately|right\s+(?:before|after))\b", said):
            question = question.rstrip("?. ") + " for the direct ones"
        elif widened or re.search(r"\b(?:all|every|everything|to\s+the\s+end|indirect|indirectly|transitively|whole)\b", said):
            question = question.rstrip("?. ") + " for all steps"
    if (m := _REPORTED.search(question)) and not _QUESTION_START.match(question):
        head, question = question[:m.start()], question[m.end():]  # "the incoming inspection asks what part p5116 is"
        if _DEMONSTRATIVE.search(question) and len(numbers := list(dict.fromkeys(PART_NUMBER.findall(head)))) == 1:
            # "a technician found a box labelled p14839 and wants to know what that part is": that number
            question = _DEMONSTRATIVE.sub(f"part {numbers[0]}", question, count=1)
    question = _LEAD.sub("", question)
    question = _LEAVES.sub(" at the end", question)
    if ((m := _IF.match(question)) and not re.search(r"\d", m.group(1)) and not named_things(m.group(1), names)
            and not re.search(r"\b(?:add|adding|added|sum|summing|summed|total)\b", m.group(1))
            and not re.search(r"\b(?:altogether|together|combined|in\s+total|both)\b", m.group(2))):  # "if I add up every operation time": the ask
        question = m.group(2)  # "if one person builds a whole speaker, how many seconds ...": the condition says nothing
    if ((m := _TOPIC.match(question)) and re.match(r"(?:everything|all|every|which|what)\b", m.group(1))
            and (tail := _WHAT_IS_IT.fullmatch(m.group(2).strip()))):
        # "everything that has to be finished before X - what is it(, including the indirect steps)?": the topic is the question
        return (m.group(1) + (" " + tail.group(1) if tail.group(1) else "")).strip()
    if (len(context) == 1 and _CAN_START_NOW.match(question) and len(numbered := _two_steps(context[0])) == 1
            and re.search(r"\b(?:just\s+)?(?:finished|done|complete|completed)\b", context[0])):
        return f"which steps come directly after {numbered[0]}"  # "SMV3 op 50 just finished. Which operations can start now?"
    if (len(context) == 1 and _TIME_OF_IT.match(question) and (slow := _SLOW.match(context[0].strip(" .!")))):
        return f"how long does {slow.group(1)} take"  # "The leak check at the end of MPB2 seems slow. What time is it given?"
    done = [m for s in context if (m := _JUST_DONE.match(s.strip(" .!")))]
    if _NEXT_BARE.match(question) and len(done) == 1:
        # "I've just fitted the USB-C socket on a TCC5. What's the next operation?": next after what was just done
        return f"what comes directly after once {done[0].group(2)} is {done[0].group(1)}"
    acts = [a for s in context if (a := _action(s.strip(" .!")))]
    if len(context) == 1 and len(acts) == 1 and _NEXT_BARE.match(question):
        return f"what comes directly after the step where {acts[0]}"  # "the lower burr screws are tight. what's the next operation?"
    if (len(context) == 1 and len(acts) == 1 and (order.words_pattern().search(question) or re.search(r"\b(?:left|remaining)\b|\bfinished\s+first\b", question))
            and (m := _BACK.search(question)) and not _WHICH_IS_THAT.match(question)):
        # "Caller wants to fit the relief cartridge on his LCV7. What must be done before that step?", "the detent
        # cap is on and tightened. What comes straight after that?": the step is what the context says is done
        # "what's left to do from here": after that step; "the full chain that has to be finished first": before it
        lead = "after " if re.match(r"from\b", m.group(0)) else "before " if m.group(0) == "first" else ""
        question = question[:m.start()] + f"{lead}the step where {acts[0]}" + question[m.end():]
    if m := _DOING.match(question):
        # "I'm setting up a bench for the PWH2 hubs tomorrow, what tools want laying out?": what the writer is doing is context
        context = [m.group(1)] + context
        question = m.group(2)
    pieces = _CLAUSE.split(question)
    if len(pieces) > 1:
        # The last clause that starts like a question is the question; what stands before it is context.
        starts = [i for i, p in enumerate(pieces) if _QUESTION_START.match(p.strip())]
        if (starts and starts[-1] > 0 and _CONTEXT.search(" ".join(pieces[:starts[-1]]))
                and _CONTENT.search(re.sub(_FILLER, " ", " ".join(pieces[starts[-1]:])))):  # "..., can you give it?": the whole
            k = starts[-1]
            context = [" ".join(pieces[:k])] + context
            question = " ".join(pieces[k:])
    if context and re.search(r"\btool(?:s|ing)?\b", " ".join(context)) and re.match(
            r"what\s+(?:does|do|will)\s+(?:the\s+)?(?:whole\s+|entire\s+|full\s+)?(?:routing|job|build|process|it|they)\s+need\b", question):
        return "which tools does the whole routing need"  # "I'm pulling tools from the crib for an HKB5 - what does the whole routing need?"
    # a step by number before a name: "start the stem assembly install (op 110) earlier ... before it"
    named = (_step_mentions(" ".join(context)) or named_things(" ".join(context), names)) if context else []
    where = _WHERE_STEP.findall(" ".join(context)) if context else []
    steps_named = _step_mentions(" ".join(context)) if context else []
    if context and _IS_THAT_RIGHT.match(question) and len(context) == 1:
        # "the line lead says the lock nut has to be tightened before the diaphragm goes in. Is that right?": the claim
        claim = re.sub(r"^(?:(?:hi|hello)\b[^,]*,\s*)?(?:[a-z ]{1,30}?\s+(?:says|said|claims|told\s+me|thinks|reckons)\s+(?:that\s+)?)?", "",
                       context[0].strip(" .!"))
        return f"is it correct that {claim}"
    if context and _WHICH_IS_THAT.match(question) and len(where) == 1:
        question = f"which step is where {where[0]}"  # "... the bit where the seal gets pressed in. Which operation is that?"
    elif context and _WHICH_IS_THAT.match(question) and not where and len(context) == 1 and not steps_named:
        # "on SCC6 the unit is hooked up to the PV simulator to check the charging current. Which step number is that?":
        # the context sentence describes the step
        said = re.sub(r"^(?:(?:on|for|in|at)\s+(?:the\s+)?[\w-]+\s*,?\s+)", "", context[0].strip(" .!"))
        question = f"which step is where {said}"
    elif (context and len(two := _two_steps(" ".join(context))) == 2
          and re.search(r"\b(?:together|combined|in\s+total|altogether|both)\b", question)
          and (m := re.search(r"\b(?:the\s+two(?:\s+(?:steps|ops|operations|jobs))?|both(?:\s+of\s+them)?|those\s+two|them)\b", question))):
        # "op 10 and op 20 are done by the same person. how long do the two take together?": those two steps
        question = question[:m.start()] + f"{two[0]} and {two[1]}" + question[m.end():]
    elif context and _THAT_ONE.search(question) and len(steps_named) == 1:
        question = _THAT_ONE.sub(steps_named[0], question, count=1)  # "... in step 6. Which steps feed directly into that one?"
    elif context and len(steps_named) == 1 and _BARE_THAT.search(question) and not _step_mentions(question):
        question = _BARE_THAT.sub(steps_named[0], question, count=1)  # "the tech is on step 3. how long should that take?"
    elif context and _AFFECTED.match(question) and len({singular(n) for n in named}) == 1:
        # "sealed ball bearings are on back order. which products are affected?": the products that use them
        question = f"which products use {named[0]}"
    elif context and _THAT_STEP.search(question) and len(where) == 1:
        question = _THAT_STEP.sub(f"the step where {where[0]}", question, count=1)
    elif (context and len(where) == 1 and _BARE_THAT.search(question) and not _step_mentions(question)
          and re.search(r"\bhow\s+(?:long|much\s+time)\b|\btime\b", question)):
        # "on pck8 there's a step where the seal gets rolled onto the piston. how long is that supposed to take?"
        question = _BARE_THAT.sub(f"the step where {where[0]}", question, count=1)
    elif (context and re.search(r"\bthere\s*[?.!]*$", question) and len(where) == 1
          and re.search(r"\bthere\s+is\s+(?:a|one)\s+(?:step|operation|station)\b", " ".join(context))):
        question = re.sub(r"\bthere(\s*[?.!]*)$", rf"in the step where {where[0]}\1", question)  # "... which part number is used there?"
    elif hit := _named_number(question, " ".join(context)):
        question = question.replace(hit[0], f"part {hit[1]}", 1)  # "on O-ring p1751 - where is that O-ring used?"
    elif context and _DEMONSTRATIVE.search(question) and len(numbers := named_things(" ".join(context), ())) == 1:
        question = _DEMONSTRATIVE.sub(f"part {numbers[0]}", question, count=1)  # "... for p5106 ... . what is that part?"
    elif context and re.match(r"how\s+many\s+(?:are\s+there|in\s+total|altogether|all\s+told)\b", question) and re.search(
            r"\b(?:steps|operations|ops)\b", " ".join(context)):
        question = "how many steps are there"  # "tech is counting the steps on the cm19 sheet ... how many are there?"
    elif context and (m := _HOW_MANY_BARE.match(question)) and named and not PART_NUMBER.search(" ".join(named)):
        # "customer lost the cap screws for the end cap on his lcv7. how many does he need?": of the first thing named
        said = " ".join(context)
        first = min(named, key=lambda n: (canon(said).find(n) if n in canon(said) else singular(said).find(n)) % 10_000)
        question = f"how many {first} {m.group(1)}"
    elif context and _PRONOUN.search(question) and len(named) == 1 and not (len(where) == 1 and _STEP_TOPIC.fullmatch(context[0].strip())):
        question = _PRONOUN.sub(named[0], question, count=1)
    elif context and _PRONOUN.search(question) and len(set(numbers := PART_NUMBER.findall(" ".join(context)))) == 1:
        question = _PRONOUN.sub(f"part {numbers[0]}", question, count=1)  # "is the end cap p12467 shared? which products use it?"
    elif (len(where) == 1 and _STEP_TOPIC.fullmatch(context[0].strip())
          and not re.search(r"\b(?:step|operation|op)\s*\d", question)):
        # "DBH5: the bit where grease is pumped into the bush - which parts are used?": the topic is a step
        if _PRONOUN.search(question):
            question = _PRONOUN.sub(f"the step where {where[0]}", question, count=1)  # "which tool is specified for it"
        else:
            question = question.rstrip("?.! ") + f" in the step where {where[0]}"
    elif ((m := _TOPIC.match(question)) and re.search(r"\b(?:step|bit|part|stage|point|job|operation|op)\s+where\b", m.group(1))
          and re.search(r"\b(?:that|it|this)\b(?!\s+(?:step|station|operation|stage|point|workstation|op|one|bit|job)\b)", m.group(2))
          and not _THAT_STEP.search(m.group(2)) and not _WHICH_IS_THAT.match(m.group(2))):
        # "CFM8, the part where the big housing is lowered over the windings: how long should that take?"
        question = re.sub(r"\b(?:that|it|this)\b", m.group(1).strip(), m.group(2), count=1)
    elif ((m := _TOPIC.match(question)) and not _CONTEXT.search(topic := _product_last(m.group(1).strip())) and _THING.search(m.group(2))
          and not re.search(r"\b(?:it|them)\s+(?:off|out|up)\b", m.group(2))  # "which task closes it out": an idiom
          and not re.fullmatch(r"[a-z]+-?\d+[a-z0-9]*", topic)  # "bsd7: ... before them": them are no product
          and not re.match(r"(?:on|in|at|for|with|from|to|by|of|during)\b", topic)):
        # "join seat to base on och4 - which ops come before it": "it" stands for the topic ("on the wiper motor, ...
        # before they mount": a place is no topic, and "they" are the people)
        question = _THING.sub(topic, re.sub(r"\b(it|that)'s\b", r"\1 is", m.group(2)), count=1)
    return question.strip()


# What a context sentence says somebody is about to do or has just done ("wants to fit the relief cartridge",
# "is about to put the wear strips on", "has just drilled the mounting holes", "the detent cap is on and tightened")
_ACTS = (re.compile(r"\b(?:can'?t|cannot|can\s+not)\s+([a-z].{3,80}?)\s+yet$"),  # "i can't connect the hoses on hqc6 yet"
         re.compile(r"\b(?:wants?|wanted|want|is\s+about|are\s+about|'s\s+about|'m\s+about|am\s+about|is\s+going|are\s+going|'m\s+going|"
                    r"needs?|has\s+to|have\s+to|is\s+ready|are\s+ready|'s\s+ready|'re\s+ready|'m\s+ready|am\s+ready|"
                    r"'m\s+waiting|am\s+waiting|is\s+waiting|are\s+waiting|'re\s+waiting)\s+to\s+([a-z].{3,80})$"),
         # "the diaphragm has just been laid on the seat": what was laid, and where
         re.compile(r"(?:^|[,:;-]\s*)((?:the|a|an)\s+[a-z][a-z0-9 -]{2,40}?\s+(?:has|have|is|are)\s+just\s+(?:been\s+)?(?:[a-z]+ed|put|set|fit|done|laid|placed|gone)\b.{0,60})$"),
         re.compile(r"\bjust\s+(?:been\s+)?((?:[a-z]+ed|put|set|fit|done|laid|placed|gone)\b.{3,80})$"),
         re.compile(r"\b(?:finished|completed|done\s+with)\s+([a-z]+ing\b.{3,80})$"),
         re.compile(r"^(?:(?:on|for|at)\s+(?:the\s+|a\s+|an\s+)?(?:[a-z0-9-]+\s+){0,4}[a-z0-9-]+\s*,\s*|(?:on|for|at)\s+(?:the\s+|a\s+|an\s+)?[a-z0-9-]+\s+|"
                    r"[a-z]+-?\d+[a-z0-9-]*(?:\s+again|(?:\s+[a-z-]+){1,4})?\s*[:,-]\s*)?"
                    r"((?:the|a|an)\s+[a-z][a-z0-9 -]{2,40}?\s+(?:is|are|gets?)\s+(?:now\s+)?(?:on|in|done|tight|in\s+place|(?:sitting|resting|lying)\s+(?:in|on)|[a-z]+ed|"
                    r"hung|set|put|laid|fit|stuck|shut|wound|bent|cut)\b.{0,60})$"),
         # "hpr4 lip seals are on"
         re.compile(r"^[a-z]+-?\d+[a-z0-9-]*\s*[:,-]?\s+((?!(?:is|are|has|have)\b)[a-z][a-z -]{2,40}?\s+(?:is|are)\s+(?:now\s+)?(?:on|in|done|tight|in\s+place|[a-z]+ed)\b.{0,60})$"),
         # "working through a ctw3 wand: the ptfe liner has just gone in"
         re.compile(r"^(?:[^:]{2,50}:\s*)?((?:the|a|an)\s+[a-z][a-z -]{2,40}?\s+(?:has|have)\s+(?:just\s+)?(?:gone|been|come)\s+(?:in|on|into|onto|[a-z]+ed)\b.{0,60})$"))
# What points back at that step in an order question: "before that step", "after that", "feed directly into that"
_BACK = re.compile(r"\b(?:that|this)\s+(?:step|operation|op|job|one)\b|\bfrom\s+(?:here|there|now|this\s+point|that\s+point)\b|(?<=finished\s)first\b(?=\s*[?.!]*$)|(?<=\s)(?:that|this|it)(?=\s*(?:,|\?|\.|!|$|\s+(?:all|to\s+the\s+end|is\s+done|gets\s+done|can\s+(?:happen|start|go|begin))))")


def _action(sentence: str) -> Optional[str]:
    for pat in _ACTS:
        if m := pat.search(sentence):
            said = re.sub(r"\s+and\s+(?:asked|asks|wants|wonders|needs)\b.*$", "", m.group(1))  # "... and asked what's next"
            return re.sub(r"\s+(?:early|now|next|first|today|please)\s*$", "", said).strip()
    return None


def _product_last(topic: str) -> str:
    """"pfh3: the lid seal", "on mpi4, the magnet ring bonding": the topic, on its product ("the lid seal on pfh3")."""
    # "the lip seal fitting on hpr4 keeps running over": the trouble is context, the step is the topic
    topic = re.sub(r"\s+(?:keeps?|is|are)\s+(?:running\s+over|running\s+late|taking\s+too\s+long|too\s+slow|slow|late|behind)\b.*$", "", topic)
    if lead := re.match(r"(?:(?:on|for|in)\s+(?:the\s+)?)?([a-z]+-?\d+[a-z0-9-]*)\s*(?:[:,]|\s-+|(?=\s+the\s+(?:step|bit|part|stage|point|operation|op)\s+where\b))\s*(.+)$", topic):
        return f"{lead.group(2)} on {lead.group(1)}"
    return topic


def _named_number(question: str, context: str) -> Optional[tuple[str, str]]:
    """("that O-ring seal", "p9203") when the question points at a name the context gives with its part number."""
    m = re.search(r"\b(?:that|this|those|these)\s+([a-z][a-z-]+(?:\s+[a-z][a-z-]+){0,2})", question)
    if not m:
        return None
    words = m.group(1).split()
    context = context + " " + question[:m.start()]  # "supplier change on O-ring p1751 - where is that O-ring used"
    for k in range(len(words), 0, -1):  # the longest name first
        name = " ".join(words[:k])
        if n := re.search(rf"\b{re.escape(name.rstrip('s'))}s?\s+(p-?\d{{2,}})\b", context):
            return f"{m.group(0).split()[0]} {name}", n.group(1)
    return None


def _step_mentions(text: str) -> list[str]:
    """"step 4", "op 70" of a context sentence (what "it" may stand for): only when there is exactly one."""
    found = list(dict.fromkeys(m.group(0) for m in re.finditer(r"\b(?:step|op|operation)\s*\d+\b", text)))
    return found if len(found) == 1 else []


def named_things(text: str, names: Iterable[str]) -> list[str]:
    """What a context clause names: its part numbers, else the knowledge base's names it contains (longest)."""
    if not text:
        return []
    numbers = list(dict.fromkeys(PART_NUMBER.findall(text)))
    if numbers:
        return numbers
    joined = f" {canon(text)} "  # canonical, as the names are
    plain = f" {singular(text)} "
    found = [n for n in names if n and len(n) > 3 and (f" {n} " in joined or f" {n} " in plain)]  # "the clock springs"
    # Keep the longest names only: "hex flange bolts" names "bolts" too.
    found = [n for n in found if not any(n != m and f" {n} " in f" {m} " for m in found)]
    return sorted(set(found))

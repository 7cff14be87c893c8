"""The planner (SchedAgent, paper §3.1-3.2, Algorithm 1): instruction to a checked task list.

It sits above knowledge, balance and scene and is the only layer that knows all three:
`resources` (what a process needs from a scene), `instruction` (the words of a task),
`tools` (the typed tools the agent calls), `agent` (the observe-reason-act loop and its
trace), `policy_rules` / `policy_llm` (who chooses the next action), `tasklist` (the plan's
subtasks) and `checker` (`assemplanner check`).
"""

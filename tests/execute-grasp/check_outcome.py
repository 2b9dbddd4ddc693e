#!/usr/bin/env python3
"""Checks the outcome a golden result's name claims, independently of its verdict fields.

Usage: check_outcome.py RESULT.json lifts|slips

lifts: the object's recorded height at the end is at least 0.8 of the commanded
lift above its height at the fixture's release (from the trajectory rows, not
from `object_rise`), the hand carries a load upwards at the end, and both
verdicts (`success`, `sensed_success`) say so.
slips: the object ends less than 0.8 of the lift above its release height, and
both verdicts say it failed.
"""
import json
import sys


def fail(message):
    print(f"FAIL: {sys.argv[1]}: {message}", file=sys.stderr)
    sys.exit(1)


def main():
    if len(sys.argv) != 3 or sys.argv[2] not in ("lifts", "slips"):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    result = json.load(open(sys.argv[1]))
    attempt = result["attempts"][result["chosen_attempt"]]
    columns = attempt["trajectory"]["columns"]
    rows = attempt["trajectory"]["rows"]
    step, z, force_z = columns.index("step"), columns.index("object_z"), columns.index("hand_force_z")
    lift = next(p for p in attempt["phases"] if p["name"] == "lift")
    at_release = next(r for r in rows if r[step] == lift["first_step"] - 1)
    rise = rows[-1][z] - at_release[z]
    lifted = rise >= 0.8 * attempt["lift_height"]
    print(f"object rose {rise:.4f} m of {attempt['lift_height']} m; hand force z {rows[-1][force_z]:.3f} N; "
          f"success {result['success']}, sensed_success {result['sensed_success']}")
    if sys.argv[2] == "lifts":
        if not lifted:
            fail(f"claims a lift, but the object rose {rise} m")
        if rows[-1][force_z] <= 0.0:
            fail("claims a lift, but the hand carries no load at the end")
        if not (result["success"] and result["sensed_success"]):
            fail("claims a lift, but a verdict says it failed")
    else:
        if lifted:
            fail(f"claims a slip, but the object rose {rise} m")
        if result["success"] or result["sensed_success"]:
            fail("claims a slip, but a verdict says it held")


main()

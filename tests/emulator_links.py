"""Link settings for the tests' clean runs against the hand emulators.

The emulators answer from threads of the test's own process, which shares the machine's cores
with the real-time loop and with whatever else runs: on a loaded 2-core machine a reply can
come tens of milliseconds late while nothing is wrong with the link (with two busy processes
beside the suite, 15–30 ms timeouts ended clean runs with "no reply within 0.015 s"). A clean
run is there to show the grasp, not the link's fault detection, so it waits longer and polls
may come further apart before they count as stale; the fault tests keep their own tight
timeouts, since detecting a dead link within a period is what they check.
"""

CLEAN_TIMEOUT_S = 0.1
"""Transaction timeout (s) of a clean run's link."""

CLEAN_RETRIES = 1
"""Retries of a clean run's failed transaction."""

CLEAN_STALE_PERIODS = 8
"""Periods between successful polls before a clean run's data count as stale: room for one
timed-out attempt and its retry (2 × 0.1 s) at the 40 ms period."""

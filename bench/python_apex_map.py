"""The cost of one ApexMap call from Python, on both engines: the same call
as BM_ApexMapCall and BM_ApexMapCallNative of bench/bench_hop.cpp (the
Fig. 6 scenario at <analysis accuracy>, one hop from the hop in place),
the fastest of several repetitions, in microseconds; and the call's own
cost, the Python and binding work around the hop, timed on an apex the
hopper refuses before integrating (the trunk below horizontal): an upper
bound, since it includes that check. docs/performance.md puts them beside
the C++ figures.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_apex_map.py
"""

import math
import os
import timeit

import numpy as np

import vppsim

SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "scenarios",
                        "tslip-fig6-vppc-fp.xml")


def fastest(call, number):
    return min(timeit.repeat(call, number=number, repeat=5)) / number


for engine, calls in (("simbody", 200), ("native", 5000)):
    F = vppsim.ApexMap(SCENARIO, set={"simulate@engine": engine})
    S = F.start
    F(S)  # the first hop sets up the integrator's workspace
    hop = fastest(lambda: F(S), calls)
    refused = np.array([S[0], math.radians(200), 0.0, 0.0])
    call = fastest(lambda: F.hop(refused), 20000)
    print(f"{engine:8s} {hop * 1e6:9.2f} us per F(S) from Python, of which at most {call * 1e6:.2f} us "
          f"the call itself ({100 * call / hop:.1f} %)")

# Graph overhead per frame (grabber -> buffer -> processor -> buffer -> writer) next to
# baselines measured in the same run. A program printing figures, not a timed test.
vg_add_bench(vg_graph_bench SOURCES graph_latency_bench.cpp LIBS vg_graph vg_core)

//! Full-field wind file readers (Bladed-style .wnd with .sum, TurbSim .bts).

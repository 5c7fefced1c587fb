"""Floating-point reference models of what the AGC computes in fixed point."""

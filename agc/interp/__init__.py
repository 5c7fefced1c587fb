"""The interpretive language, native: the LGC's interpreter as Python routines that read and
write the running job's erasable cells (REF §7), bit for bit what Luminary099's interpreter
computes, and charging the MCT clock what it takes (docs/interpreter.md)."""

# Filename:	main.agc
# Purpose:	The project rope as it stands: the operating layer (system.agc), P00, and the
#		demonstration 2-second cycle (cycle.agc) until flight programs exist.
#		`agc asm programs/system/main.agc -o system.bin`; `agc run` assembles and runs it.

$system.agc
$cycle.agc

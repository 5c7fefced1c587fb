# Filename:	main.agc
# Purpose:	The project rope as it stands: the operating layer and P00, no flight programs
#		yet.  `agc asm programs/system/main.agc -o system.bin`.

$system.agc

		SETLOC	4400
RESTARTTAB	OCT	0		# no restart groups are used yet
		OCT	0
		OCT	0
		OCT	0
		OCT	0
		OCT	0

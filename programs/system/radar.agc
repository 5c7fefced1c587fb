# Filename:	radar.agc
# Purpose:	The radar interrupt of the project rope.  A program reads a radar by writing
#		channel 13 with a select code (1 RR range, 2 RR range rate, 4/5/6 LR velocity
#		X/Y/Z, 7 LR altitude) and the activity bit (bit 4), as Luminary's RADAR READ
#		INITIALIZATION does; when the word is in RNRAD the radar interrupt comes here.
#		Like Luminary's RADAREAD it stores the word by its select code in the radar
#		downlink cells (DNRRANGE -1 + select: DNRRANGE, DNRRDOT, DNLRVELX .. DNLRALT, at
#		Luminary099's addresses), then counts the reads in RADCOUNT and returns.

RNRAD		EQUALS	46		# the radar input counter (shifted in by SHINC/SHANC)
CHAN13		EQUALS	13		# channel 13: radar select bits 1-3, activity bit 4

		SETLOC	1333		# Luminary099: RENDEZVOUS AND LANDING RADAR DOWNLINK STORAGE
DNRRANGE	ERASE	+6		# @SP 1 B-14  RR range (select 1)
DNRRDOT		EQUALS	DNRRANGE +1	# RR range rate (select 2)
DNINDEX		EQUALS	DNRRDOT +1	# the select code of the last read
DNLRVELX	EQUALS	DNINDEX +1	# LR velocity X, Y, Z (selects 4, 5, 6)
DNLRVELY	EQUALS	DNLRVELX +1
DNLRVELZ	EQUALS	DNLRVELY +1
DNLRALT		EQUALS	DNLRVELZ +1	# LR altitude (select 7)
RADCOUNT	ERASE			# @SP 1 B-14  radar words read

		SETLOC	4200		# fixed-fixed: the exit restores the interrupted BBANK
RADARUPT	TS	BANKRUPT	# the interrupted BBANK (the lead-in's XCH left it in A)
		CAF	RADSEL
		EXTEND
		RAND	CHAN13
		TS	DNINDEX
		EXTEND			# select 0: nothing was asked for
		BZF	RADEXIT
		CA	RNRAD
		INDEX	DNINDEX
		TS	DNRRANGE -1
		INCR	RADCOUNT
RADEXIT		CA	BANKRUPT
		XCH	BBANK
		DXCH	ARUPT
		RESUME

RADSEL		OCT	7

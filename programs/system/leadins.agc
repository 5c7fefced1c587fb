# Filename:	leadins.agc
# Purpose:	The interrupt vectors (4 words each from 4000, REF §4).  GOJAM goes to GOPROG,
#		T3RUPT to the Waitlist, T4RUPT to the display driver, KEYRUPT1 to PINBALL; the
#		others are unused by the system and return at once.

		SETLOC	4000
		INHINT			# GOJAM: power-up and hardware restarts
		CAF	GOBB
		XCH	BBANK
		TCF	GOPROG

		RESUME			# T6RUPT
		NOOP
		NOOP
		NOOP

		RESUME			# T5RUPT
		NOOP
		NOOP
		NOOP

		DXCH	ARUPT		# T3RUPT: the Waitlist
		CAF	T3RPTBB
		XCH	BBANK
		TCF	T3RUPT

		DXCH	ARUPT		# T4RUPT: the display
		CAF	T4RPTBB
		XCH	BBANK
		TCF	T4RUPT

		DXCH	ARUPT		# KEYRUPT1: a key for PINBALL
		CAF	KEYRPTBB
		XCH	BBANK
		TCF	KEYRUPT1

		RESUME			# KEYRUPT2
		NOOP
		NOOP
		NOOP

		RESUME			# UPRUPT
		NOOP
		NOOP
		NOOP

		RESUME			# DOWNRUPT
		NOOP
		NOOP
		NOOP

		RESUME			# RADAR RUPT
		NOOP
		NOOP
		NOOP

		RESUME			# HANDRUPT
		NOOP
		NOOP
		NOOP

		EBANK=	LST1
GOBB		BBCON	GOPROG
T3RPTBB		BBCON	T3RUPT
T4RPTBB		BBCON	T4RUPT
KEYRPTBB	BBCON	KEYRUPT1

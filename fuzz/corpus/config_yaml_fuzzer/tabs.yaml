bridge:
	spans: 3

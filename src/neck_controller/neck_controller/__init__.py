"""Hill-type neck muscles with a 25 Hz voluntary and a 4 kHz reflex controller."""

#!/usr/bin/env python3
"""Writes the two example recordings of `chassis sound analyse` (docs/cli.md), 16-bit mono WAV at 16 kHz:

  idle.wav   2 s of a four-cylinder engine at idle as heard in the cabin, synthetic: the firing frequency
             (800 rpm, two firings per revolution: 26.7 Hz) and its harmonics, falling 6 dB per harmonic, over
             seeded broadband noise 30 dB down; peak 0.5 of full scale.
  cal94.wav  1 s of a 1 kHz calibrator tone at 0.25 of full scale (the 94 dB reference of the same chain).

The signals are made here (standard library only) so that the files can be made again: python3 make_recordings.py
"""
import math
import random
import struct
import wave

RATE = 16000


def write(name, samples):
    with wave.open(name, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(RATE)
        w.writeframes(b"".join(struct.pack("<h", max(-32767, min(32767, round(s * 32767)))) for s in samples))


def idle():
    rng = random.Random(2026)
    firing = 800 / 60 * 2
    raw = []
    for i in range(2 * RATE):
        t = i / RATE
        s = sum(10 ** (-6 * (h - 1) / 20) * math.sin(2 * math.pi * h * firing * t + h) for h in range(1, 9))
        raw.append(s + 0.03 * rng.gauss(0, 1))
    peak = max(abs(s) for s in raw)
    return [0.5 * s / peak for s in raw]


if __name__ == "__main__":
    write("idle.wav", idle())
    write("cal94.wav", [0.25 * math.sin(2 * math.pi * 1000 * i / RATE) for i in range(RATE)])

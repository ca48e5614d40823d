"""Spearman's rank correlation, as Core/Instruments/DrapeValidation.h's
rankCorrelation computes it: for drape_validation.py, and for the test that
recomputes clothsim --validate's figure (plain Python, no ParaView)."""


def ranks(values):
    """Ranks from 1, ties given their mean rank."""
    order = sorted(range(len(values)), key=lambda k: values[k])
    r = [0.0] * len(values)
    k = 0
    while k < len(order):
        last = k
        while last + 1 < len(order) and values[order[last + 1]] == values[order[k]]:
            last += 1
        for m in range(k, last + 1):
            r[order[m]] = 0.5 * (k + last) + 1.0
        k = last + 1
    return r


def spearman(a, b):
    """Spearman's rank correlation (as DrapeValidation.h's rankCorrelation); None when undefined."""
    if len(a) < 2:
        return None
    ra, rb = ranks(a), ranks(b)
    mean = 0.5 * (len(a) + 1)
    sab = sum((x - mean) * (y - mean) for x, y in zip(ra, rb))
    saa = sum((x - mean) ** 2 for x in ra)
    sbb = sum((y - mean) ** 2 for y in rb)
    return sab / (saa * sbb) ** 0.5 if saa > 0 and sbb > 0 else None

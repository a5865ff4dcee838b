"""What the tools' self-tests share: a record of checks (a line per check, "ok" or "FAIL",
the failed labels kept for the summary) and a writer of the solver's CSV records
(gauges.csv, theory.csv: a `t` column, then one column per name)."""
import os

import numpy as np


class Checks:
    """The checks of one self-test; `width` pads the labels, `digits` the values printed."""

    def __init__(self, width=58, digits=6):
        self.width, self.digits = width, digits
        self.failures = []

    def _record(self, label, ok, detail):
        print("%-4s %-*s %s" % ("ok" if ok else "FAIL", self.width, label, detail))
        if not ok:
            self.failures.append(label)

    def near(self, label, value, expected, tol):
        """|value - expected| <= tol, printing the measured value."""
        d = self.digits
        self._record(label, abs(value - expected) <= tol,
                     "%.*g (expected %.*g +- %.2g)" % (d, value, d, expected, tol))

    def true(self, label, ok, detail=""):
        self._record(label, bool(ok), detail)

    def summary(self, tool):
        """Prints the outcome; the exit status (1 if any check failed)."""
        if self.failures:
            print("%s selftest: %d check(s) FAILED" % (tool, len(self.failures)))
            return 1
        print("%s selftest: all checks passed" % tool)
        return 0


def write_csv(path, t, columns, fmt="%.12g"):
    """A record as the solver writes it: t, then `columns` (name: values) in their order."""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    names = list(columns)
    np.savetxt(path, np.column_stack([t] + [columns[n] for n in names]), delimiter=",", fmt=fmt,
               header="t," + ",".join(names), comments="")

"""Proof obligations: the machinery (:mod:`.obligation`), exact decision procedures and the
obligations of each generic model kind; the papers' own claims are in :mod:`symrep.apps`."""

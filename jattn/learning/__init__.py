"""What Nico learns: the arm's forward model, reaching and pointing (and later, joint attention)."""

"""What Nico perceives: colour blobs, stereo triangulation (and later, head pose)."""

"""What Nico perceives: colour blobs, stereo triangulation, head pose."""

import cv2

# One OpenCV thread in every process that perceives (the package's import runs once per process,
# in a stage's workers too). The stages run in parallel by processes (``--jobs``, make's two at
# once; ``execution._computing`` pins BLAS to one thread for the same reason): on images this
# small a second thread only adds its hand-over, and on two shared cores it waits for a core
# (a 48x48 head window: inRange 2.6x, connected components 1.4x faster with one thread). Each
# pixel is computed alike either way, so the results do not depend on it.
cv2.setNumThreads(1)

# The chapters follow the memo's sections in its order (issue 3); numbered, so that figures
# and equations are numbered by chapter (Fig. 5.1, (5.3)).
format: jb-book
root: book/index
defaults:
  numbered: true
chapters:
  - file: book/introduction
  - file: book/basic-mechanics
  - file: book/euler-lagrange
  - file: book/column
  - file: book/second-link
  - file: book/third-link
  - file: book/gravity
  - file: book/loads
  - file: book/offsets
  - file: book/whole-arm
  - file: book/verification
  - file: book/control
  - file: book/notation
  # appendices: the arm in other tools (frames, URDF, MJCF) and the Python API
  - file: book/frames
  - file: book/api

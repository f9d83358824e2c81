format: jb-book
root: book/index
chapters:
  - file: book/introduction
  - file: book/12-control

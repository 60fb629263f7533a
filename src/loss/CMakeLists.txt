# Header-only: the loss definitions shared by the back-end and the training
# tool (README.md in this folder).

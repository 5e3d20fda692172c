"""The reproduction report: flies the paper's tables and figures and writes docs/reproduction/."""

"""The class cycle around the grader: exam papers from seeded variants (exam.py), the class
report and its statistics after grading, and a feedback sheet per student."""

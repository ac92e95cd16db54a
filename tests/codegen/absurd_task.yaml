# A task whose demonstration has a sample far outside the workspace: tandem-codegen must
# reject it, naming the file, line and column, and write nothing.
demonstration: absurd_demonstration.csv

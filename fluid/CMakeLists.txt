# fluid: see DESIGN.md; populated by its issue.

"""What determines a run: scenario files and their claims, the run info a bag carries, and
where the project's files are."""

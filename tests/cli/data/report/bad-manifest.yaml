name: typo
languge: C

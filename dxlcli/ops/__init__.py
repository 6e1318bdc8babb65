"""Operations: plain functions that return data. Usable as a library; no click, no rich."""

# utils/: see the folder's subdirectories.

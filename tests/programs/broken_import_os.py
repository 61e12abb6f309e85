# task: visual_manipulation
# expect: line 3: ModuleNotFoundError: No module named 'os'
import os

def main():
    os.system("ls")

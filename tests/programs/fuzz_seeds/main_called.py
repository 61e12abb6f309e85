def main():
    print('main')
    return [1, 2]
if __name__ == '__main__':
    main()
